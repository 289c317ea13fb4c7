// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The package's index types and flip status by their short names, for the
// tests that walk triangulations by index: one using-directive
// (`using namespace intrinsic_test::index_names;`) instead of a block of
// using-declarations in each of them.

#ifndef INTRINSIC_TEST_SUPPORT_INDEX_NAMES_H
#define INTRINSIC_TEST_SUPPORT_INDEX_NAMES_H

#include <CGAL/Intrinsic_triangulations/Index_types.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>  // Flip_status

namespace intrinsic_test {
namespace index_names {

using CGAL::Intrinsic_triangulations::Edge_index;
using CGAL::Intrinsic_triangulations::Face_index;
using CGAL::Intrinsic_triangulations::Flip_status;
using CGAL::Intrinsic_triangulations::Halfedge_index;
using CGAL::Intrinsic_triangulations::size_type;
using CGAL::Intrinsic_triangulations::Vertex_index;

} // namespace index_names
} // namespace intrinsic_test

#endif // INTRINSIC_TEST_SUPPORT_INDEX_NAMES_H
