// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_TRANSFER_FUNCTIONS_H
#define CGAL_INTRINSIC_TRIANGULATIONS_TRANSFER_FUNCTIONS_H

// Forwarding header: this header moved to
// <CGAL/Intrinsic_triangulations/Common_subdivision/transfer_functions.h> (see CHANGELOG.md).
#include <CGAL/Intrinsic_triangulations/Common_subdivision/transfer_functions.h>

#endif
