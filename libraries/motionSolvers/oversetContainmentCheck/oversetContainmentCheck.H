/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Class
    Foam::oversetContainmentCheck

Description
    Stops a run whose moving overset component is about to leave the
    background mesh, before the mesh is moved.

    A self-propelled swimmer's block travels through the background; once
    it passes the background's boundary its acceptors have no donors and
    the flow fails later with an unhelpful message (or silently gives
    garbage forces). The check applies when the moved cells form a mesh
    component of their own (they share no point with the other cells, as
    an overset block merged into its background does); it then compares
    every moved point with the bounding box of the other cells' points
    where they are now (a background that follows the body moves too) and
    stops with a FatalError giving the time, the number of points outside
    and where they are, consistently on every processor.

SourceFiles
    oversetContainmentCheck.C

\*---------------------------------------------------------------------------*/

#ifndef oversetContainmentCheck_H
#define oversetContainmentCheck_H

#include "polyMesh.H"
#include "boundBox.H"
#include "bitSet.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class oversetContainmentCheck
{
    // Private data

        const polyMesh& mesh_;

        //- The moved points (mesh point labels)
        labelList movedPoints_;

        //- The other cells' points: the background
        labelList otherPoints_;

        //- Points counted on this processor (each point once globally)
        bitSet isMasterPoint_;

        //- Bounding box of the other cells' points at construction, over
        //- all processors
        boundBox background_;


public:

    // Constructors

        //- Construct for the given moved points, which must not be used
        //- by any cell outside the moved component (see New), and the
        //- points of the other cells
        oversetContainmentCheck
        (
            const polyMesh& mesh,
            const labelUList& movedPoints,
            const labelUList& otherPoints
        );


    // Selectors

        //- The check for the component formed by the given cells, or
        //- nullptr when they are not a separate component (they share
        //- points with other cells) or there are no other cells
        static autoPtr<oversetContainmentCheck> New
        (
            const polyMesh& mesh,
            const labelUList& movedCells
        );


    // Member Functions

        //- The background's bounding box at construction
        const boundBox& background() const
        {
            return background_;
        }

        //- FatalError if the given mesh points put a moved point outside
        //- the bounding box of the background's given points
        void check(const pointField& points, const word& context) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
