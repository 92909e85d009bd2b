// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/geometry/row_runs.h>

#include <algorithm>
#include <utility>

namespace callipack::geometry {

RowRunParts::RowRunParts(const uchar *bits, int width, int height, qsizetype bytesPerLine, bool set,
                         Connectivity connectivity)
{
    if (!bits || width <= 0 || height <= 0)
        return;
    // A run of the row below touches a run above when they overlap, or (8-connected) when they
    // are one pixel apart diagonally.
    const int reach = connectivity == Connectivity::Eight ? 1 : 0;
    std::vector<std::size_t> previous, current; // the runs of the row above and of this row
    for (int y = 0; y < height; ++y) {
        const uchar *row = bits + qsizetype(y) * bytesPerLine;
        current.clear();
        for (int x = 0; x < width;) {
            const int end = runEnd(row, x, width);
            if ((row[x] != 0) == set) {
                current.push_back(m_runs.size());
                m_runs.push_back({y, x, end});
                m_parent.push_back(m_parent.size());
            }
            x = end;
        }
        // Both lists are in x order: one sweep joins each run with those above it that touch it.
        std::size_t j = 0;
        for (const std::size_t i : current) {
            const Run &r = m_runs[i];
            while (j < previous.size() && m_runs[previous[j]].x1 + reach <= r.x0)
                ++j;
            for (std::size_t k = j; k < previous.size() && m_runs[previous[k]].x0 < r.x1 + reach; ++k)
                join(i, previous[k]);
        }
        std::swap(previous, current);
    }
}

std::size_t RowRunParts::part(std::size_t i) const
{
    while (m_parent[i] != i) {
        m_parent[i] = m_parent[m_parent[i]]; // path halving
        i = m_parent[i];
    }
    return i;
}

void RowRunParts::join(std::size_t a, std::size_t b)
{
    a = part(a);
    b = part(b);
    if (a != b) // the earlier run stays the part's name
        m_parent[std::max(a, b)] = std::min(a, b);
}

std::vector<std::size_t> RowRunParts::parts() const
{
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < m_runs.size(); ++i)
        if (part(i) == i)
            out.push_back(i);
    return out;
}

std::vector<long long> RowRunParts::areas() const
{
    std::vector<long long> out(m_runs.size(), 0);
    for (std::size_t i = 0; i < m_runs.size(); ++i)
        out[part(i)] += m_runs[i].x1 - m_runs[i].x0;
    return out;
}

} // namespace callipack::geometry
