# A downstream project: uses the *installed* package through find_package.
# Configured, built and run by run_consumer_test.cmake (CTest: install_consumer).
cmake_minimum_required(VERSION 3.20)
project(Intrinsic_triangulations_consumer LANGUAGES CXX)

find_package(Intrinsic_triangulations 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE CGAL::Intrinsic_triangulations)
