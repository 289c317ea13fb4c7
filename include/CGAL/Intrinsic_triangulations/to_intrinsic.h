// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_TO_INTRINSIC_H
#define CGAL_INTRINSIC_TRIANGULATIONS_TO_INTRINSIC_H

// Forwarding header: this header moved to
// <CGAL/Intrinsic_triangulations/Common_subdivision/to_intrinsic.h> (see CHANGELOG.md).
#include <CGAL/Intrinsic_triangulations/Common_subdivision/to_intrinsic.h>

#endif
