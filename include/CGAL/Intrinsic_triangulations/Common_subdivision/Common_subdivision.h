// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_COMMON_SUBDIVISION_COMMON_SUBDIVISION_H
#define CGAL_INTRINSIC_TRIANGULATIONS_COMMON_SUBDIVISION_COMMON_SUBDIVISION_H

/// \file Common_subdivision/Common_subdivision.h
/// The common subdivision of the input surface and an intrinsic triangulation
/// tracked with integer coordinates, all of it: the class
/// (`Common_subdivision_complex.h`), its construction and closed-form counts
/// (`make_common_subdivision.h`) and its copy into a mesh
/// (`copy_common_subdivision.h`).

#include <CGAL/Intrinsic_triangulations/Common_subdivision/Common_subdivision_complex.h>
#include <CGAL/Intrinsic_triangulations/Common_subdivision/copy_common_subdivision.h>
#include <CGAL/Intrinsic_triangulations/Common_subdivision/make_common_subdivision.h>

#endif // CGAL_INTRINSIC_TRIANGULATIONS_COMMON_SUBDIVISION_COMMON_SUBDIVISION_H
