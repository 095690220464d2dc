/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "oversetContainmentCheck.H"
#include "Time.H"
#include "bitSet.H"
#include "syncTools.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::oversetContainmentCheck::oversetContainmentCheck
(
    const polyMesh& mesh,
    const labelUList& movedPoints,
    const labelUList& otherPoints
)
:
    mesh_(mesh),
    movedPoints_(movedPoints),
    otherPoints_(otherPoints),
    isMasterPoint_(syncTools::getMasterPoints(mesh)),
    background_(mesh.points(), otherPoints, true)
{}


// * * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::oversetContainmentCheck>
Foam::oversetContainmentCheck::New
(
    const polyMesh& mesh,
    const labelUList& movedCells
)
{
    bitSet isMovedCell(mesh.nCells());
    isMovedCell.set(movedCells);

    // Points of moved cells and points of the other cells, synchronised so
    // that a point on a processor boundary counts for both sides
    boolList inMoved(mesh.nPoints(), false);
    boolList inOther(mesh.nPoints(), false);
    forAll(mesh.cellPoints(), celli)
    {
        boolList& used = isMovedCell.test(celli) ? inMoved : inOther;
        for (const label pointi : mesh.cellPoints()[celli])
        {
            used[pointi] = true;
        }
    }
    syncTools::syncPointList(mesh, inMoved, orEqOp<bool>(), false);
    syncTools::syncPointList(mesh, inOther, orEqOp<bool>(), false);

    bool shared = false;
    bool haveOther = false;
    forAll(inMoved, pointi)
    {
        shared = shared || (inMoved[pointi] && inOther[pointi]);
        haveOther = haveOther || inOther[pointi];
    }
    reduce(shared, orOp<bool>());
    reduce(haveOther, orOp<bool>());

    if (shared || !haveOther)
    {
        return nullptr;
    }
    return autoPtr<oversetContainmentCheck>::New
    (
        mesh, findIndices(inMoved, true), findIndices(inOther, true)
    );
}


// * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * * * //

void Foam::oversetContainmentCheck::check
(
    const pointField& points,
    const word& context
) const
{
    // The background where it is now; a point on its boundary is inside (2D
    // overset meshes share their empty planes), the tolerance is round-off
    // of the span
    const boundBox current(points, otherPoints_, true);
    boundBox inside(current);
    inside.inflate(1e-9);

    label nMoved = 0;
    label nOutside = 0;
    boundBox outside;
    for (const label pointi : movedPoints_)
    {
        const bool counted = isMasterPoint_.test(pointi);
        nMoved += counted;
        if (!inside.contains(points[pointi]))
        {
            nOutside += counted;
            outside.add(points[pointi]);
        }
    }
    reduce(nMoved, sumOp<label>());
    reduce(nOutside, sumOp<label>());
    if (nOutside == 0)
    {
        return;
    }
    outside.reduce();

    FatalErrorInFunction
        << context << ": at time " << mesh_.time().timeName()
        << " the moving overset block would leave the background mesh: "
        << nOutside << " of " << nMoved << " moved points lie outside the background's bounding box "
        << current << ", in the box " << outside << "." << nl
        << "    The run stops here, before the mesh is moved; every time"
        << " written so far is intact." << nl
        << "    Extend the background mesh in the direction of travel, or"
        << " end the run earlier."
        << exit(FatalError);
}


// ************************************************************************* //
