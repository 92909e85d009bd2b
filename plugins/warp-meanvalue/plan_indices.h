// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Cyclic indices of the plan's samples (mean_value_warp_plan*.cpp).

namespace callipack::warp {

/// index mod n in [0, n), for any index.
inline int wrap(int index, int n)
{
    index %= n;
    return index < 0 ? index + n : index;
}

/// wrap() for an index in [−n, 2n).
inline int wrapOnce(int index, int n)
{
    return index < 0 ? index + n : (index >= n ? index - n : index);
}

} // namespace callipack::warp
