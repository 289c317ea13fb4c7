// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_NO_CORRESPONDENCE_H
#define CGAL_INTRINSIC_TRIANGULATIONS_NO_CORRESPONDENCE_H

// Forwarding header: this header moved to
// <CGAL/Intrinsic_triangulations/Correspondence/No_correspondence.h> (see CHANGELOG.md).
#include <CGAL/Intrinsic_triangulations/Correspondence/No_correspondence.h>

#endif
