// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_COPY_COMMON_SUBDIVISION_H
#define CGAL_INTRINSIC_TRIANGULATIONS_COPY_COMMON_SUBDIVISION_H

// Forwarding header: this header moved to
// <CGAL/Intrinsic_triangulations/Common_subdivision/copy_common_subdivision.h> (see CHANGELOG.md).
#include <CGAL/Intrinsic_triangulations/Common_subdivision/copy_common_subdivision.h>

#endif
