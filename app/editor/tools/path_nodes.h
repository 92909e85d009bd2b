// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <QPainterPath>
#include <QPointF>

#include <optional>

namespace callipack::app {

/// Node edits on a QPainterPath made of moveTo, lineTo and cubicTo (a subregion traced by potrace,
/// a warped glyph outline). Nodes are named by element index, as the node tool shows them; an
/// on-curve node is a moveTo, a lineTo or the last point of a cubic. A closed subpath's first
/// and last points coincide and count as one node. Each edit returns the new path and the element
/// index of the node it concerns in it, or nullopt when the edit does not apply.
struct NodeEdit {
    QPainterPath path;
    int element = -1;
};

/// True for an element that is an on-curve node.
bool isOnCurveNode(const QPainterPath &path, int element);

/// Inserts an on-curve node on the segment nearest to `at` (within `tolerance`), splitting a
/// cubic with de Casteljau so the shape does not change.
std::optional<NodeEdit> insertNode(const QPainterPath &path, const QPointF &at, double tolerance);

/// Deletes an on-curve node, joining its two segments into one (two cubics become one cubic with
/// their outer handles; a line stays a line). Refused when its subpath would keep fewer than
/// three nodes (closed) or two (open).
std::optional<NodeEdit> deleteNode(const QPainterPath &path, int element);

/// Whether an on-curve node is smooth: the handles on both sides are collinear with it.
bool isSmoothNode(const QPainterPath &path, int element);

/// Toggles a node between smooth (handles made collinear, each keeping its length; lines on
/// either side become cubics) and corner (handles pointed along the chords to the neighbours).
std::optional<NodeEdit> toggleSmooth(const QPainterPath &path, int element);

} // namespace callipack::app
