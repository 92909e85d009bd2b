// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the level-set growth's two files share (level_set_growth.cpp: the growth itself;
// level_set_seeding.cpp: the starting clusters and connected regions): the padded grid's moves
// with their 5-7-11 chamfer weights, the pixel flags, union-find for forced groups.
#include <QCoreApplication>

#include <cstdint>
#include <limits>
#include <vector>

namespace callipack::subdivide::growth {

inline constexpr int kPad = 2; // the 16-neighbourhood reaches two pixels out
inline constexpr int32_t kUnreached = std::numeric_limits<int32_t>::max();
inline constexpr int kMoves = 16;
// 5-7-11 chamfer weights: axial, diagonal, knight.
inline constexpr int kAxial = 5;
inline constexpr int kDiagonal = 7;
inline constexpr int kKnight = 11;
inline constexpr int kBuckets = kKnight + 1; // Dial's ring must exceed the largest weight

struct Move {
    int dx, dy, weight;
};
inline constexpr Move kMoveTable[kMoves] = {
    {1, 0, kAxial},     {0, 1, kAxial},      {-1, 0, kAxial},     {0, -1, kAxial},
    {1, 1, kDiagonal},  {-1, 1, kDiagonal},  {-1, -1, kDiagonal}, {1, -1, kDiagonal},
    {2, 1, kKnight},    {1, 2, kKnight},     {-1, 2, kKnight},    {-2, 1, kKnight},
    {-2, -1, kKnight},  {-1, -2, kKnight},   {1, -2, kKnight},    {2, -1, kKnight},
};

inline constexpr uint8_t kUsable = 1;
inline constexpr uint8_t kDone = 2;
inline constexpr uint8_t kOrphan = 4;
inline constexpr uint8_t kViaStart = 16;
inline constexpr uint8_t kViaGroup = 17;

inline int sign(int v) { return (v > 0) - (v < 0); }

// Notes for the user: one context for lupdate and at run time (translations/README.md).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(LevelSetGrowth)
};

// Union-find with path halving over an index array.
inline int32_t findRoot(std::vector<int32_t> &parent, int32_t i)
{
    while (parent[i] != i) {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    return i;
}

inline void unite(std::vector<int32_t> &parent, int32_t a, int32_t b)
{
    a = findRoot(parent, a);
    b = findRoot(parent, b);
    if (a == b)
        return;
    if (a < b)
        parent[b] = a;
    else
        parent[a] = b;
}

} // namespace callipack::subdivide::growth
