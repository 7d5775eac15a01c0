#pragma once

// Shapes that several environments' scenes share, in world coordinates (hdrl/scene.hpp).

#include "hdrl/scene.hpp"

namespace hdrl::envs_detail {

// Gymnasium's palette, so that the pictures look like its renderers' pictures.
inline constexpr Colour kBlack{0, 0, 0};
inline constexpr Colour kWhite{255, 255, 255};
inline constexpr Colour kGrey{128, 128, 128};
inline constexpr Colour kFlagYellow{204, 204, 0};
// Where the agent is, in the worlds that Gymnasium has no picture of (Chain, DeepSea).
inline constexpr Colour kAgentBlue{40, 70, 160};

// The box [left, right] x [bottom, top] of a body's own frame, turned counterclockwise by
// `angle` (rad) about the frame's origin, which then sits at `origin`.
Polygon turned_box(Point origin, double angle, double left, double right, double bottom, double top,
                   Colour fill);

// The point (x, y) of a body's frame, turned and placed as turned_box places the box.
Point turned_point(Point origin, double angle, double x, double y);

// The axis-aligned rectangle [left, right] x [bottom, top].
Polygon rectangle(double left, double right, double bottom, double top, Colour fill);

}  // namespace hdrl::envs_detail
