// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Automatic initial placement of the letters in reading order — the paper's first item of future
// work (§6). The method is described in docs/placement.md.
#include <callipack/stages/subdivider.h>

namespace callipack::subdivide {

/// Seeds for input.letterShapes.size() letters: inside the container (outside exclusions),
/// spread over the whole shape including its protrusions, consecutive letters next to each
/// other, read left to right and top to bottom; and the thin parts of the shape left out of the
/// packing as exclusion curves (thin_parts.h; parameter `thinParts`). Throws StageError when the
/// container has too little room for the letters.
stages::PlacementResult placeLettersInReadingOrder(const stages::PlacementInput &input,
                                                   const QVariantMap &parameters,
                                                   stages::Progress &progress);

} // namespace callipack::subdivide
