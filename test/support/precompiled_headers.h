// The headers most test translation units include, precompiled once for every
// test executable (test/CMakeLists.txt, INTRINSIC_PRECOMPILED_HEADERS): parsing
// them is a third of an unoptimized test translation unit's compile time.
// Nothing here is needed by a test to compile: each test file still includes
// what it uses, and the examples and the CLI are built without it, so a library
// header that misses an include still fails to build there.
#ifndef INTRINSIC_TEST_SUPPORT_PRECOMPILED_HEADERS_H
#define INTRINSIC_TEST_SUPPORT_PRECOMPILED_HEADERS_H

#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>
#include <CGAL/Intrinsic_triangulations/IO/itri.h>
#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Laplacian.h>
#include <CGAL/Intrinsic_triangulations/Refinement/delaunay_refine.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_2.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#endif
