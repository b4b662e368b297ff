#pragma once
/// \file SolidGeometry.hpp
/// \brief The solid regions of a case (bed, side walls, blocks, a gate) as polygons, their
/// wetted boundary as segments that each belong to a named patch, and the fixed ghost
/// particles built from them (jumpGenerate; doc/jumpGenerate.md, "Bed and structures").
///
/// Ghost rule (Marrone et al. 2011, fixed ghost particles): every node of the particle lattice
/// inside a solid, within 'layers' dx of the wetted boundary, is a ghost; its interpolation
/// node ('mirror') is its image through the nearest point of the wetted boundary, and it
/// belongs to that segment's patch. Where the nearest point is a segment's interior, the image
/// is the mirror image across the segment (a flat wall, the faces of a block); where it is a
/// vertex, the image is the point reflection through that vertex. That happens in the
/// quadrant diagonally behind a corner where the solid wraps round the fluid (the foot of a
/// sill on the bed, the bottom corners of a tank): those ghosts look into the fluid through
/// the corner, as Marrone et al. do. Inside a corner that the fluid wraps round (the crest
/// of a sill, the lip of a gate) each ghost takes the nearer face; the two sets meet on the
/// bisector.
///
/// Wetted boundary: the edges of every polygon, split where other polygons touch or cross
/// them, without the pieces that lie against another solid (a block's base on the bed, the
/// bed under a side wall). Edges marked 'dry' (the far sides of the bed polygon, the top of
/// a gate above the domain) are no walls at all.
///
/// The lattice is one grid for fluid and ghosts: nodes outside every solid are fluid (below
/// the water), nodes inside are ghosts (near a wall), so that the kernel sums next to a wall
/// of any slope see a complete lattice.

#include "core/Types.hpp"

#include <string>
#include <vector>

namespace wcsph::generation {

/// One closed polygon of solid (any orientation; stored counter-clockwise). edgeDry[e] marks
/// edge e (points[e] -> points[e + 1]) as no wall.
struct SolidPolygon {
    std::vector<Vector2> points;
    std::vector<bool> edgeDry; ///< empty: every edge is a wall
    int patch = 0;             ///< index into SolidGeometry::patchNames()
};

/// A piece of wetted boundary: from a to b, with the outward normal of the solid (into the
/// fluid).
struct WallSegment {
    Vector2 a, b;
    Vector2 normal;
    int patch = 0;
};

/// The nearest wetted-boundary point of a position.
struct NearestWall {
    Vector2 point = Vector2::Zero();
    Scalar distance = 0;
    int patch = -1; ///< -1: no wall segment at all
    bool vertex = false; ///< the nearest point is a segment's end (a corner)
};

class SolidGeometry {
public:
    /// A patch name; returns its index (the same name twice gives the same index).
    int addPatch(const std::string& name);
    /// A solid polygon (at least 3 points, no repeated point, not self-intersecting: throws
    /// wcsph::Error naming 'what' otherwise).
    void addSolid(SolidPolygon polygon, const std::string& what);
    /// Builds the wetted segments; call once after the last addSolid.
    void finalise();

    const std::vector<std::string>& patchNames() const { return patches_; }
    const std::vector<SolidPolygon>& solids() const { return solids_; }
    const std::vector<WallSegment>& segments() const { return segments_; }

    /// Whether x lies strictly inside a solid (a point on a boundary is outside).
    bool inside(const Vector2& x) const;
    /// Whether x lies strictly inside solid s.
    bool insideSolid(std::size_t s, const Vector2& x) const;
    /// The nearest point of the wetted boundary.
    NearestWall nearest(const Vector2& x) const;
    /// The distance to the wetted boundary, negative inside a solid.
    Scalar signedDistance(const Vector2& x) const;

private:
    Scalar extent_ = 1; ///< the bounding box's largest side: the scale of the tolerances
    std::vector<std::string> patches_;
    std::vector<SolidPolygon> solids_;
    std::vector<WallSegment> segments_;
};

/// Signed area of a closed polygon (positive: counter-clockwise).
Scalar signedArea(const std::vector<Vector2>& points);
/// Whether two closed segments intersect (touching counts); tol relative to their length.
bool segmentsIntersect(const Vector2& a, const Vector2& b, const Vector2& c, const Vector2& d);
/// Whether a closed polygon's edges cross or touch anywhere but at shared neighbours' ends.
bool selfIntersecting(const std::vector<Vector2>& points);
/// The nearest point of segment [a, b] to x, and whether it is an end.
Vector2 nearestOnSegment(const Vector2& a, const Vector2& b, const Vector2& x, bool& atEnd);

} // namespace wcsph::generation
