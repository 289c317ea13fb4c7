// Compiles test/support/precompiled_headers.h once; the test executables reuse it.
