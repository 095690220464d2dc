/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Class
    Foam::closedSurfaceInside

Description
    Inside/outside test of points against a closed triangulated surface (an
    overset block's body), by the parity of ray crossings.

    A point is inside when a ray from it crosses the surface an odd number of
    times. Three rays in fixed, mutually skew directions vote (a ray that
    grazes an edge can miscount; two rays rarely do at the same point). A
    point within the tolerance of the surface is "on" it and counted outside:
    the fluid side wins, so a cell centre on a wall stays a fluid cell.

    For a 2D mesh (one empty direction) the body's wall faces are an extruded
    outline, open at the empty patches: the rays are then kept in the plane
    of the mesh, where the outline is closed.

    The triangles are binned once per construction in a uniform grid of the
    plane normal to each ray, so a query tests only the triangles its ray can
    hit.

    Used by swimOversetStencil (see doc/overset.md); unit-tested in
    tests/unit/closedSurfaceInside.C.

SourceFiles
    closedSurfaceInside.C

\*---------------------------------------------------------------------------*/

#ifndef closedSurfaceInside_H
#define closedSurfaceInside_H

#include "pointField.H"
#include "boundBox.H"
#include "FixedList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class closedSurfaceInside
{
public:

    //- Classification of a point
    enum location { OUTSIDE = 0, INSIDE = 1, ON_SURFACE = 2 };


private:

    //- Triangles of one ray direction's grid
    struct rayGrid
    {
        vector dir;
        vector e1;
        vector e2;
        scalar min1 = 0, min2 = 0, delta1 = 1, delta2 = 1;
        label n1 = 1, n2 = 1;
        //- Triangle indices per bin (compressed rows)
        labelList offsets;
        labelList triangles;
    };

    // Private data

        //- Triangle vertices, three per triangle
        pointField vertices_;

        //- Bounding box of the surface
        boundBox bounds_;

        //- Distance below which a point is on the surface
        scalar tolerance_;

        //- One grid per ray direction
        FixedList<rayGrid, 3> grids_;


    // Private Member Functions

        void buildGrid(rayGrid& grid) const;

        //- Sets the ray directions and builds their grids (construction)
        void buildGrids(const label emptyDir);

        //- Crossings of the ray from p; sets onSurface if a crossing is
        //  within the tolerance of p
        label crossings(const rayGrid&, const point& p, bool& onSurface) const;


public:

    // Constructors

        //- Construct from triangle vertices (three per triangle, any
        //  orientation) and the mesh's empty direction (-1 for 3D).
        //  The tolerance is relative to the surface's bounding-box size.
        closedSurfaceInside
        (
            const pointField& triangleVertices,
            const label emptyDir = -1,
            const scalar relTolerance = 1e-9
        );

        //- The same, taking over the triangle vertices
        closedSurfaceInside
        (
            pointField&& triangleVertices,
            const label emptyDir = -1,
            const scalar relTolerance = 1e-9
        );


    // Member Functions

        //- The surface's bounding box
        const boundBox& bounds() const
        {
            return bounds_;
        }

        //- Number of triangles
        label size() const
        {
            return vertices_.size()/3;
        }

        //- Classify a point
        location classify(const point& p) const;

        //- Strictly inside (not on the surface)
        bool inside(const point& p) const
        {
            return classify(p) == INSIDE;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
