/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "swimOversetStencil.H"
#include "profiling.H"
#include "checkedDict.H"
#include "addToRunTimeSelectionTable.H"
#include "oversetPolyPatch.H"
#include "wallPolyPatch.H"
#include "processorPolyPatch.H"
#include "syncTools.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "edgeHashes.H"
#include "Tuple2.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(swimOversetStencil, 0);
    addToRunTimeSelectionTable(cellCellStencil, swimOversetStencil, mesh);
}

namespace
{
    // Relative tolerance of the point-in-cell test (of the cell's size):
    // far above round-off, far below any geometric feature
    constexpr Foam::scalar containTolerance = 1e-9;

    // Largest gap (of the cell's size) between warped cells' face planes
    // that a point may fall into and still find its donor
    constexpr Foam::scalar gapTolerance = 0.25;

    // Longest walk before a search from scratch
    constexpr Foam::label maxWalk = 200;

    // Sort a stencil by its centres (tolerant lexicographic order) so every
    // decomposition sums the weights in the same order
    void sortStencil(Foam::labelList& ids, Foam::pointList& pts)
    {
        using namespace Foam;
        labelList order(identity(ids.size()));
        scalar scale = 0;
        for (const point& p : pts)
        {
            scale = max(scale, mag(p));
        }
        const scalar tol = donorCandidate::distanceTolerance*scale;
        std::stable_sort
        (
            order.begin(), order.end(),
            [&](label a, label b)
            {
                for (direction d = 0; d < 3; ++d)
                {
                    if (mag(pts[a][d] - pts[b][d]) > tol)
                    {
                        return pts[a][d] < pts[b][d];
                    }
                }
                return false;
            }
        );
        ids = labelList(UIndirectList<label>(ids, order));
        pts = pointList(UIndirectList<point>(pts, order));
    }
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

bool Foam::swimOversetStencil::readSurfaceCells(const checkedDict& dict)
{
    const word mode = dict.getOrDefault<word>("surfaceCells", "hole");
    if (mode != "acceptor" && mode != "hole")
    {
        FatalIOErrorInFunction(dict)
            << "surfaceCells " << mode << " is not one of hole (the cells a"
            << " body's surface passes through are holes, but where their"
            << " acceptor layer would find no solved donor) or acceptor"
            << " (they are acceptors)." << exit(FatalIOError);
    }
    return mode == "hole";
}


void Foam::swimOversetStencil::readZones()
{
    const labelList& zoneID = this->zoneID();

    label maxZone = -1;
    forAll(zoneID, celli)
    {
        if (zoneID[celli] < 0)
        {
            FatalIOErrorInFunction(dict_)
                << "The cell field zoneID has the negative value "
                << zoneID[celli] << " at cell " << celli << " ("
                << mesh_.cellCentres()[celli] << "): zones are numbered"
                << " 0, 1, ... (0 the background)." << exit(FatalIOError);
        }
        maxZone = max(maxZone, zoneID[celli]);
    }
    nZones_ = returnReduce(maxZone, maxOp<label>()) + 1;

    labelList nCells(nZones_, Zero);
    forAll(zoneID, celli)
    {
        ++nCells[zoneID[celli]];
    }
    zoneCells_.setSize(nZones_);
    forAll(zoneCells_, zonei)
    {
        zoneCells_[zonei].setSize(nCells[zonei]);
    }
    nCells = Zero;
    forAll(zoneID, celli)
    {
        const label z = zoneID[celli];
        zoneCells_[z][nCells[z]++] = celli;
    }
    Pstream::listCombineGather(nCells, plusEqOp<label>());
    Pstream::listCombineScatter(nCells);
    forAll(nCells, zonei)
    {
        if (nCells[zonei] == 0)
        {
            FatalIOErrorInFunction(dict_)
                << "Zone " << zonei << " of " << nZones_ << " has no cells:"
                << " the cell field zoneID must number the mesh zones"
                << " 0 to " << nZones_ - 1 << " without gaps."
                << exit(FatalIOError);
        }
    }
    if (nZones_ < 2)
    {
        FatalIOErrorInFunction(dict_)
            << "The cell field zoneID has a single zone: an overset mesh"
            << " needs a background (0) and at least one block."
            << exit(FatalIOError);
    }

    // Points of each zone (a point belongs to one zone: zones share none),
    // in increasing order: the scans over them every update read the
    // points in memory order
    zonePoints_.setSize(nZones_);
    forAll(zoneCells_, zonei)
    {
        bitSet seen(mesh_.nPoints());
        for (const label celli : zoneCells_[zonei])
        {
            seen.set(mesh_.cellPoints()[celli]);
        }
        zonePoints_[zonei] = seen.toc();
    }
}


void Foam::swimOversetStencil::findBodyPatches()
{
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    const labelList& zoneID = this->zoneID();

    if (holeCuttingPatchNames_.size())
    {
        // Every name must match a patch
        for (const wordRe& name : holeCuttingPatchNames_)
        {
            if (pbm.patchSet(wordRes(1, name), false).empty())
            {
                FatalIOErrorInFunction(dict_)
                    << "holeCuttingPatches: no patch matches '" << name
                    << "'; the mesh's patches are " << pbm.names()
                    << exit(FatalIOError);
            }
        }
    }

    DynamicList<label> patches, zones;
    forAll(pbm, patchi)
    {
        const polyPatch& pp = pbm[patchi];
        if (pp.coupled())
        {
            continue;
        }
        const bool listed = holeCuttingPatchNames_.size()
         && holeCuttingPatchNames_.match(pp.name());
        if (holeCuttingPatchNames_.size() && !listed)
        {
            continue;
        }
        if (!listed && !isA<wallPolyPatch>(pp))
        {
            continue;
        }

        // Each zone's faces of the patch are a body of their own (merged
        // blocks share patch names). A body has the fluid outside: the face
        // normals (out of the fluid) point into it and the enclosed signed
        // volume is negative; a domain's outer wall has the opposite sign
        const label nZones = max(nZones_, label(1));
        scalarList volume(nZones, Zero);
        boolList has(nZones, false);
        forAll(pp, i)
        {
            const label zonei = zoneID[pp.faceCells()[i]];
            volume[zonei] += pp.faceCentres()[i] & pp.faceAreas()[i];
            has[zonei] = true;
        }
        Pstream::listCombineGather(volume, plusEqOp<scalar>());
        Pstream::listCombineScatter(volume);
        Pstream::listCombineGather(has, orEqOp<bool>());
        Pstream::listCombineScatter(has);
        forAll(volume, zonei)
        {
            if (!has[zonei] || (!listed && volume[zonei] >= 0))
            {
                continue;
            }
            patches.append(patchi);
            zones.append(zonei);
            if (log_)
            {
                Info<< "swimOverset: patch " << pp.name() << " in zone "
                    << zonei << " cuts holes in the other zones" << endl;
            }
        }
    }
    bodyPatches_.transfer(patches);
    bodyPatchZone_.transfer(zones);
}


void Foam::swimOversetStencil::findOversetPatches()
{
    DynamicList<label> patches;
    forAll(mesh_.boundaryMesh(), patchi)
    {
        if (isA<oversetPolyPatch>(mesh_.boundaryMesh()[patchi]))
        {
            patches.append(patchi);
        }
    }
    oversetPatches_.transfer(patches);
}


void Foam::swimOversetStencil::findBodyFaces()
{
    // The body faces of each zone, and the points and edges of its samples
    // (each once per processor): the mesh's topology, set once
    const faceList& faces = mesh_.faces();
    bodies_.setSize(nZones_);
    List<DynamicList<label>> bodyFaces(nZones_), bodyPoints(nZones_);
    List<DynamicList<label>> pointEnd(nZones_), edgeEnd(nZones_);
    List<DynamicList<edge>> bodyEdges(nZones_);
    List<labelHashSet> seenPoints(nZones_);
    List<edgeHashSet> seenEdges(nZones_);
    forAll(bodyPatches_, i)
    {
        const polyPatch& pp = mesh_.boundaryMesh()[bodyPatches_[i]];
        const label zonei = bodyPatchZone_[i];
        forAll(pp, facei)
        {
            if (zoneID()[pp.faceCells()[facei]] != zonei)
            {
                continue;
            }
            const face& f = faces[pp.start() + facei];
            bodyFaces[zonei].append(pp.start() + facei);
            bodies_[zonei].nTriangles += f.size();
            forAll(f, k)
            {
                if (seenPoints[zonei].insert(f[k]))
                {
                    bodyPoints[zonei].append(f[k]);
                }
                const edge e(f[k], f.nextLabel(k));
                if (seenEdges[zonei].insert(e))
                {
                    bodyEdges[zonei].append(e);
                }
            }
            pointEnd[zonei].append(bodyPoints[zonei].size());
            edgeEnd[zonei].append(bodyEdges[zonei].size());
        }
    }
    forAll(bodies_, zonei)
    {
        bodies_[zonei].faces.transfer(bodyFaces[zonei]);
        bodies_[zonei].points.transfer(bodyPoints[zonei]);
        bodies_[zonei].edges.transfer(bodyEdges[zonei]);
        bodies_[zonei].pointEnd.transfer(pointEnd[zonei]);
        bodies_[zonei].edgeEnd.transfer(edgeEnd[zonei]);
    }
}


Foam::PtrList<Foam::closedSurfaceInside>
Foam::swimOversetStencil::bodySurfaces
(
    const pointField& points,
    surfaceSamples& samples
) const
{
    const faceList& faces = mesh_.faces();
    const bool current = &points == &mesh_.points();

    // Triangles (fan round the face centre) of the local faces per zone,
    // and the surface's samples: every face's centre, points and edge
    // midpoints, gathered from every processor
    PtrList<closedSurfaceInside> surfaces(nZones_);
    samples.points.setSize(nZones_);
    samples.groupEnd.setSize(nZones_);
    forAll(bodies_, zonei)
    {
        const bodyTopology& body = bodies_[zonei];
        pointField tri(3*body.nTriangles);
        pointField sample
        (
            body.faces.size() + body.points.size() + body.edges.size()
        );
        labelList groupEnd(body.faces.size());
        label t = 0, s = 0, pointi = 0, edgei = 0;
        forAll(body.faces, i)
        {
            const face& f = faces[body.faces[i]];
            const point c =
                current
              ? mesh_.faceCentres()[body.faces[i]]
              : f.centre(points);
            sample[s++] = c;
            forAll(f, k)
            {
                tri[t++] = points[f[k]];
                tri[t++] = points[f.nextLabel(k)];
                tri[t++] = c;
            }
            for (; pointi < body.pointEnd[i]; ++pointi)
            {
                sample[s++] = points[body.points[pointi]];
            }
            for (; edgei < body.edgeEnd[i]; ++edgei)
            {
                const edge& e = body.edges[edgei];
                sample[s++] = 0.5*(points[e.first()] + points[e.second()]);
            }
            groupEnd[i] = s;
        }
        pointField all(gathered(std::move(tri)));
        if (all.size())
        {
            surfaces.set
            (
                zonei, new closedSurfaceInside(std::move(all), emptyDir_)
            );
        }
        samples.points[zonei] = gathered(std::move(sample));
        samples.groupEnd[zonei] = gatheredEnds(groupEnd);
    }
    return surfaces;
}


Foam::pointField Foam::swimOversetStencil::gathered(pointField&& local)
{
    if (!Pstream::parRun())
    {
        return std::move(local);
    }
    List<pointField> all(Pstream::nProcs());
    all[Pstream::myProcNo()].transfer(local);
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    return ListListOps::combine<pointField>(all, accessOp<pointField>());
}


Foam::labelList Foam::swimOversetStencil::gatheredEnds
(
    const labelList& localEnds
)
{
    List<labelList> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = localEnds;
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    label shift = 0;
    for (labelList& ends : all)
    {
        const label n = ends.size() ? ends.last() : 0;
        for (label& end : ends)
        {
            end += shift;
        }
        shift += n;
    }
    return ListListOps::combine<labelList>(all, accessOp<labelList>());
}


void Foam::swimOversetStencil::cellsNear
(
    const boundBox& bb,
    const label skipZone,
    DynamicList<label>& cells
)
{
    // Each zone's octree holds its cells' bounding boxes: the cells whose
    // box meets bb, in O(log N + the cells found)
    const treeBoundBox box(bb);
    for (label zonei = 0; zonei < nZones_; ++zonei)
    {
        if (zonei == skipZone || zoneCells_[zonei].empty())
        {
            continue;
        }
        const labelList& zoneCells = tree(zonei).shapes().cellLabels();
        const label n = cells.size();
        boxQueries_[zonei].find(box, cells);
        for (label i = n; i < cells.size(); ++i)
        {
            cells[i] = zoneCells[cells[i]];
        }
    }
}


Foam::labelList Foam::swimOversetStencil::surfaceCells
(
    const surfaceSamples& samples,
    const pointField& points,
    const scalarList& zoneMove,
    DynamicList<label>* sampleOf
)
{
    // Every cell that contains a sample (a sample on a face belongs to
    // the cells on both sides: no choice that the cell order or the
    // decomposition could change): of the cells whose box meets the
    // sample's box (the sample grown by the step's largest displacement
    // where the cells' positions are not the current ones), those that
    // contain it. One query in each zone's octree per group of samples
    // (a body face's), with the box round the group's sample boxes; each
    // sample then tests the cells found against its own box
    const bool current = &points == &mesh_.points();
    const scalar grow =
        (current ? 0 : max(zoneMove)) + 1e-9*mesh_.bounds().mag();
    const vector d = vector::uniform(grow);
    DynamicList<label> cells, near;
    forAll(samples.points, bodyZone)
    {
        const pointField& pts = samples.points[bodyZone];
        label start = 0;
        for (const label end : samples.groupEnd[bodyZone])
        {
            treeBoundBox groupBox(boundBox::invertedBox);
            for (label i = start; i < end; ++i)
            {
                groupBox.add(pts[i] - d);
                groupBox.add(pts[i] + d);
            }
            for (label zonei = 0; zonei < nZones_; ++zonei)
            {
                if (zonei == bodyZone || zoneCells_[zonei].empty())
                {
                    continue;
                }
                const treeDataCell& shapes = tree(zonei).shapes();
                near.clear();
                boxQueries_[zonei].find(groupBox, near);
                const bool at = !current && zoneMove[zonei] != 0;
                for (label i = start; i < end; ++i)
                {
                    const point& p = pts[i];
                    const treeBoundBox box(boundBox(p - d, p + d));
                    for (const label shapei : near)
                    {
                        const label celli = shapes.cellLabels()[shapei];
                        if
                        (
                            shapes.overlaps(shapei, box)
                         && (at ? containsAt(celli, p, points) : contains(celli, p))
                        )
                        {
                            cells.append(celli);
                            if (sampleOf)
                            {
                                sampleOf->append(i);
                            }
                        }
                    }
                }
            }
            start = end;
        }
    }
    return labelList(std::move(cells));
}


void Foam::swimOversetStencil::cutHoles
(
    const PtrList<closedSurfaceInside>& surfaces,
    const surfaceSamples& samples
)
{
    const pointField& C = mesh_.cellCentres();

    cellTypes_.setSize(mesh_.nCells());
    cellTypes_ = CALCULATED;
    forAll(surfaces, bodyZone)
    {
        if (!surfaces.set(bodyZone))
        {
            continue;
        }
        // Only the cells of the other zones near the body get the test
        const closedSurfaceInside& surf = surfaces[bodyZone];
        DynamicList<label> near;
        cellsNear(surf.bounds(), bodyZone, near);
        for (const label celli : near)
        {
            if (surf.bounds().contains(C[celli]) && surf.inside(C[celli]))
            {
                cellTypes_[celli] = HOLE;
            }
        }
    }
    // The other cells that a body's surface passes through: a thin part of
    // a body (a trailing edge thinner than the cells) has few cell centres
    // inside it, and as it moves the cells round it would change between
    // hole, acceptor and fluid cell every few steps; they are holes
    // (surfaceCells hole) or acceptors
    // (surfaceCells hole), but those whose acceptor layer would find no
    // solved donor (keepSurfaceAcceptors), or acceptors
    surfaceHoleCells_.reset();
    surfaceHoleCells_.resize(mesh_.nCells());
    for (const label celli : surfaceCells(samples, mesh_.points(), {}))
    {
        if (cellTypes_[celli] == HOLE)
        {
            // Inside the body, or listed before (a cell holds many samples)
            continue;
        }
        if (surfaceHoles_ && !surfaceAcceptors_.test(celli))
        {
            cellTypes_[celli] = HOLE;
            surfaceHoleCells_.set(celli);
        }
        else
        {
            cellTypes_[celli] = INTERPOLATED;
        }
    }
}


bool Foam::swimOversetStencil::containsAt
(
    const label celli,
    const point& p,
    const pointField& points
) const
{
    // The face-plane test of contains() on the cell's faces at the points
    const faceList& faces = mesh_.faces();
    const labelList& own = mesh_.faceOwner();
    scalar worst = -GREAT;
    scalar maxArea = 0;
    for (const label f : mesh_.cells()[celli])
    {
        const vector S = faces[f].areaNormal(points);
        const scalar magS = mag(S);
        if (magS < VSMALL)
        {
            continue;
        }
        maxArea = max(maxArea, magS);
        const scalar s = ((p - faces[f].centre(points)) & S)/magS;
        worst = max(worst, own[f] == celli ? s : -s);
    }
    return worst <= containTolerance*std::sqrt(maxArea);
}


Foam::point Foam::swimOversetStencil::cellCentre
(
    const label celli,
    const pointField& points
) const
{
    // Pyramids on the faces from the face-centre average, as OpenFOAM's
    // own cell centres
    const cell& c = mesh_.cells()[celli];
    const faceList& faces = mesh_.faces();
    point estimate(Zero);
    for (const label facei : c)
    {
        estimate += faces[facei].centre(points);
    }
    estimate /= c.size();
    point sum(Zero);
    scalar volume = 0;
    for (const label facei : c)
    {
        const face& f = faces[facei];
        const point fc = f.centre(points);
        const scalar v = mag((f.areaNormal(points) & (fc - estimate)))/3;
        sum += v*(0.75*fc + 0.25*estimate);
        volume += v;
    }
    return volume > VSMALL ? sum/volume : estimate;
}


bool Foam::swimOversetStencil::wasHole(const label celli) const
{
    // The old holes as cutHoles finds them: the cells the old surfaces
    // passed through where those are holes, and the cells whose old centre
    // lies inside another zone's old body
    if (old_.surfaceCells.test(celli))
    {
        return true;
    }
    const label zonei = zoneID()[celli];
    bool centred = false;
    point c = mesh_.cellCentres()[celli];
    forAll(old_.surfaces, bodyZone)
    {
        if (bodyZone == zonei || !old_.surfaces.set(bodyZone))
        {
            continue;
        }
        const closedSurfaceInside& surf = old_.surfaces[bodyZone];
        if (!centred && old_.zoneMove[zonei] > 0)
        {
            c = cellCentre(celli, mesh_.oldPoints());
            centred = true;
        }
        if (surf.bounds().contains(c) && surf.inside(c))
        {
            return true;
        }
    }
    return false;
}


void Foam::swimOversetStencil::refreshUncovered()
{
    // The cells that were holes at the start of the step (the mesh's old
    // points: the same in an uninterrupted and a restarted run) and are not
    // holes now carry a hole's values (in the old-time fields too): each is
    // interpolated for this update, and no stencil reads it
    uncovered_.reset();
    uncovered_.resize(mesh_.nCells());
    const pointField& oldPoints = mesh_.oldPoints();
    old_.surfaces.clear();
    old_.zoneMove.clear();
    old_.surfaceCells.reset();
    old_.surfaceCells.resize(mesh_.nCells());
    if (&oldPoints == &mesh_.points())
    {
        return;
    }
    surfaceSamples oldSamples;
    old_.surfaces = bodySurfaces(oldPoints, oldSamples);
    // Each zone's largest point displacement in the step: a zone that has
    // not moved has its old cell centres where they are now
    old_.zoneMove.setSize(nZones_);
    old_.zoneMove = Zero;
    forAll(zonePoints_, zonei)
    {
        scalar& move = old_.zoneMove[zonei];
        for (const label pointi : zonePoints_[zonei])
        {
            move = max(move, magSqr(mesh_.points()[pointi] - oldPoints[pointi]));
        }
        move = std::sqrt(move);
    }
    const scalar maxMove = max(old_.zoneMove);
    if (surfaceHoles_)
    {
        for
        (
            const label celli
          : surfaceCells(oldSamples, oldPoints, old_.zoneMove)
        )
        {
            old_.surfaceCells.set(celli);
            if (cellTypes_[celli] != HOLE)
            {
                cellTypes_[celli] = INTERPOLATED;
                uncovered_.set(celli);
            }
        }
    }
    forAll(old_.surfaces, bodyZone)
    {
        if (!old_.surfaces.set(bodyZone))
        {
            continue;
        }
        // The cells move with their zones: the old body's box, grown by
        // the step's largest displacement, holds their current boxes
        boundBox near(old_.surfaces[bodyZone].bounds());
        near.min() -= vector::uniform(maxMove);
        near.max() += vector::uniform(maxMove);
        DynamicList<label> cells;
        cellsNear(near, bodyZone, cells);
        for (const label celli : cells)
        {
            if
            (
                cellTypes_[celli] != HOLE
             && !uncovered_.test(celli)
             && wasHole(celli)
            )
            {
                cellTypes_[celli] = INTERPOLATED;
                uncovered_.set(celli);
            }
        }
    }
}


void Foam::swimOversetStencil::refreshUncovered(const labelList& kept)
{
    // Again, with the surface holes in kept turned acceptors: the cells
    // uncovered before still are (they are not holes now either), and of
    // the kept cells those that were holes at the start of the step
    for (const label celli : uncovered_)
    {
        cellTypes_[celli] = INTERPOLATED;
    }
    if (old_.zoneMove.empty())
    {
        return;
    }
    for (const label celli : kept)
    {
        if (!uncovered_.test(celli) && wasHole(celli))
        {
            cellTypes_[celli] = INTERPOLATED;
            uncovered_.set(celli);
        }
    }
}


void Foam::swimOversetStencil::addLayers()
{
    const labelList& own = mesh_.faceOwner();
    const labelList& nei = mesh_.faceNeighbour();
    const label nInternal = mesh_.nInternalFaces();

    // Layer 1 seeds: cells along overset patches
    labelList layer(mesh_.nCells(), -1);
    for (const label patchi : oversetPatches_)
    {
        for (const label celli : mesh_.boundaryMesh()[patchi].faceCells())
        {
            if (cellTypes_[celli] != HOLE)
            {
                cellTypes_[celli] = INTERPOLATED;
                layer[celli] = 1;
            }
        }
    }

    // Each layer: the non-hole face neighbours of the previous one (holes
    // are layer 0), through processor faces too
    forAll(cellTypes_, celli)
    {
        if (cellTypes_[celli] == HOLE)
        {
            layer[celli] = 0;
        }
    }
    for (label l = 1; l <= nLayers_; ++l)
    {
        labelList nbrLayer;
        syncTools::swapBoundaryCellList(mesh_, layer, nbrLayer);

        labelList next(layer);
        auto grow = [&](const label celli, const label from)
        {
            if (from == l - 1 && layer[celli] < 0)
            {
                next[celli] = l;
                cellTypes_[celli] = INTERPOLATED;
            }
        };
        for (label facei = 0; facei < nInternal; ++facei)
        {
            grow(own[facei], layer[nei[facei]]);
            grow(nei[facei], layer[own[facei]]);
        }
        for (label facei = nInternal; facei < mesh_.nFaces(); ++facei)
        {
            const label bFacei = facei - nInternal;
            const label patchi = mesh_.boundaryMesh().whichPatch(facei);
            if (mesh_.boundaryMesh()[patchi].coupled())
            {
                grow(own[facei], nbrLayer[bFacei]);
            }
        }
        // The overset-patch seeds are layer 1 already; keep them
        layer.transfer(next);
    }
}


Foam::scalar Foam::swimOversetStencil::cellLength(const label celli) const
{
    scalar a = 0;
    for (const label facei : mesh_.cells()[celli])
    {
        a = max(a, mag(mesh_.faceAreas()[facei]));
    }
    return std::sqrt(a);
}


Foam::scalar Foam::swimOversetStencil::outside
(
    const label celli,
    const point& p,
    label& facei
) const
{
    const vectorField& Sf = mesh_.faceAreas();
    const vectorField& Cf = mesh_.faceCentres();
    const labelList& own = mesh_.faceOwner();

    scalar worst = -GREAT;
    facei = -1;
    for (const label f : mesh_.cells()[celli])
    {
        const scalar magS = mag(Sf[f]);
        if (magS < VSMALL)
        {
            continue;
        }
        scalar s = ((p - Cf[f]) & Sf[f])/magS;
        if (own[f] != celli)
        {
            s = -s;
        }
        if (s > worst)
        {
            worst = s;
            facei = f;
        }
    }
    return worst;
}


bool Foam::swimOversetStencil::contains
(
    const label celli,
    const point& p
) const
{
    label facei;
    return outside(celli, p, facei) <= containTolerance*cellLength(celli);
}


Foam::donorCandidate Foam::swimOversetStencil::candidate
(
    const label zonei,
    const label celli,
    const point& p
) const
{
    donorCandidate c;
    c.zone = zonei;
    c.proc = Pstream::myProcNo();
    c.cell = celli;
    c.volume = mesh_.cellVolumes()[celli];
    c.centre = mesh_.cellCentres()[celli];
    c.distance = mag(p - c.centre);
    label facei;
    const scalar h = cellLength(celli);
    const scalar d = outside(celli, p, facei);
    c.outside = d > containTolerance*h ? d/h : 0;
    c.fringe = cellTypes_[celli] != CALCULATED;
    return c;
}


Foam::label Foam::swimOversetStencil::canonical
(
    const label celli,
    const point& p
) const
{
    label facei;
    if (outside(celli, p, facei) < -containTolerance*cellLength(celli))
    {
        // Strictly inside: no other cell can contain p
        return celli;
    }

    const label zonei = zoneID()[celli];
    donorCandidate best = candidate(zonei, celli, p);
    labelHashSet tried;
    tried.insert(celli);
    for (const label pointi : mesh_.cellPoints()[celli])
    {
        for (const label cellj : mesh_.pointCells()[pointi])
        {
            if (tried.insert(cellj) && contains(cellj, p))
            {
                const donorCandidate c = candidate(zonei, cellj, p);
                if (donorCandidate::better(c, best))
                {
                    best = c;
                }
            }
        }
    }
    return best.cell;
}


Foam::label Foam::swimOversetStencil::walk(label celli, const point& p) const
{
    const labelList& own = mesh_.faceOwner();
    const labelList& nei = mesh_.faceNeighbour();
    label previous = -1;
    for (label step = 0; step < maxWalk; ++step)
    {
        label facei;
        if (outside(celli, p, facei) <= containTolerance*cellLength(celli))
        {
            return celli;
        }
        if (!mesh_.isInternalFace(facei))
        {
            // A wall, the zone's outer boundary or a processor boundary
            return -1;
        }
        const label next = own[facei] == celli ? nei[facei] : own[facei];
        if (next == previous)
        {
            // Oscillating between two cells (warped faces)
            return -1;
        }
        previous = celli;
        celli = next;
    }
    return -1;
}


const Foam::indexedOctree<Foam::treeDataCell>&
Foam::swimOversetStencil::tree(const label zonei)
{
    const pointField& points = mesh_.points();
    bool moved = !trees_.set(zonei);
    if (!moved && !treeChecked_[zonei])
    {
        // Once per update: has the zone moved since its octree was built?
        const pointField& p0 = treePoints_[zonei];
        const labelList& zp = zonePoints_[zonei];
        forAll(zp, i)
        {
            if (points[zp[i]] != p0[i])
            {
                moved = true;
                break;
            }
        }
    }
    treeChecked_[zonei] = true;
    if (moved)
    {
        treePoints_[zonei] = pointField(points, zonePoints_[zonei]);
        boundBox bb(treePoints_[zonei], false);
        bb.inflate(1e-4);
        trees_.set
        (
            zonei,
            new indexedOctree<treeDataCell>
            (
                treeDataCell
                (
                    true, mesh_, zoneCells_[zonei], polyMesh::FACE_PLANES
                ),
                treeBoundBox(bb), 8, 10, 6
            )
        );
        boxQueries_.set(zonei, new cellBoxQuery(trees_[zonei]));
    }
    return trees_[zonei];
}


Foam::label Foam::swimOversetStencil::searchScratch
(
    const label zonei,
    const point& p
)
{
    if (zoneCells_[zonei].empty())
    {
        return -1;
    }
    const indexedOctree<treeDataCell>& t = tree(zonei);
    const labelList& cells = t.shapes().cellLabels();

    const label i = t.findInside(p);
    if (i >= 0 && contains(cells[i], p))
    {
        return canonical(cells[i], p);
    }

    // On a face of the zone's boundary (to the tolerance): the cells round
    // the nearest centre
    const pointIndexHit hit = t.findNearest(p, GREAT);
    if (!hit.hit())
    {
        return -1;
    }
    const label celli = cells[hit.index()];
    if (contains(celli, p))
    {
        return canonical(celli, p);
    }
    // No cell contains p: it may lie in a gap between the face planes of
    // warped cells (snapped cells at a wall). The cell round the nearest
    // centre that p lies least far outside of, if that is a small part of
    // its size
    label least = -1;
    scalar leastOutside = GREAT;
    labelHashSet tried;
    for (const label pointi : mesh_.cellPoints()[celli])
    {
        for (const label cellj : mesh_.pointCells()[pointi])
        {
            if (!tried.insert(cellj))
            {
                continue;
            }
            if (contains(cellj, p))
            {
                return canonical(cellj, p);
            }
            label facei;
            const scalar d = outside(cellj, p, facei)/cellLength(cellj);
            if (d < leastOutside)
            {
                leastOutside = d;
                least = cellj;
            }
        }
    }
    return leastOutside < gapTolerance ? least : -1;
}


Foam::label Foam::swimOversetStencil::findDonor
(
    const label zonei,
    const point& p,
    const label acceptorGlobal,
    const boundBox& zoneBb,
    label& nTracked
)
{
    if (!zoneBb.valid() || !zoneBb.contains(p))
    {
        return -1;
    }
    label celli = -1;
    if (tracking_)
    {
        const auto iter = lastDonor_[zonei].cfind(acceptorGlobal);
        if (iter.found())
        {
            celli = walk(*iter, p);
            if (celli >= 0)
            {
                celli = canonical(celli, p);
                ++nTracked;
            }
        }
    }
    if (celli < 0)
    {
        celli = searchScratch(zonei, p);
    }
    if (checkTracking_ && tracking_ && celli >= 0)
    {
        const label scratch = searchScratch(zonei, p);
        if (scratch != celli)
        {
            FatalErrorInFunction
                << "checkTracking: at time " << mesh_.time().timeName()
                << " the tracked donor of the acceptor at " << p
                << " in zone " << zonei << " is cell " << celli << " ("
                << mesh_.cellCentres()[celli] << ") but the search from"
                << " scratch gives " << scratch
                << (scratch >= 0 ? " (" : "")
                << (scratch >= 0 ? mesh_.cellCentres()[scratch] : point::zero)
                << (scratch >= 0 ? ")" : "")
                << exit(FatalError);
        }
    }
    return celli;
}


Foam::labelList Foam::swimOversetStencil::markAcceptors
(
    const labelList* kept
)
{
    addLayers();
    if (refreshUncovered_ && kept)
    {
        refreshUncovered(*kept);
    }
    else if (refreshUncovered_)
    {
        refreshUncovered();
    }
    else
    {
        uncovered_.clear();
    }
    DynamicList<label> acceptors;
    forAll(cellTypes_, celli)
    {
        if (cellTypes_[celli] == INTERPOLATED)
        {
            acceptors.append(celli);
        }
    }
    return labelList(std::move(acceptors));
}


Foam::swimOversetStencil::acceptorLists
Foam::swimOversetStencil::gatherAcceptors
(
    const labelList& acceptors,
    const globalIndex& gi
) const
{
    const label myProc = Pstream::myProcNo();
    acceptorLists all;
    all.points.setSize(Pstream::nProcs());
    all.zones.setSize(Pstream::nProcs());
    all.cells.setSize(Pstream::nProcs());
    all.points[myProc] = pointField(mesh_.cellCentres(), acceptors);
    all.zones[myProc] = labelList(UIndirectList<label>(zoneID(), acceptors));
    all.cells[myProc] = acceptors;
    gi.inplaceToGlobal(all.cells[myProc]);
    Pstream::gatherList(all.points);
    Pstream::scatterList(all.points);
    Pstream::gatherList(all.zones);
    Pstream::scatterList(all.zones);
    Pstream::gatherList(all.cells);
    Pstream::scatterList(all.cells);
    return all;
}


Foam::swimOversetStencil::neighbourCells
Foam::swimOversetStencil::swapNeighbours(const globalIndex& gi) const
{
    neighbourCells nbr;
    nbr.globalIds = identity(mesh_.nCells(), gi.localStart());
    syncTools::swapBoundaryCellList(mesh_, nbr.globalIds, nbr.ids);
    syncTools::swapBoundaryCellList(mesh_, mesh_.cellCentres(), nbr.centres);

    // Across processor faces: HOLE for every cell that may not be a donor
    // cell
    labelList stencilTypes(cellTypes_);
    forAll(stencilTypes, celli)
    {
        if (!inStencil(celli))
        {
            stencilTypes[celli] = HOLE;
        }
    }
    syncTools::swapBoundaryCellList(mesh_, stencilTypes, nbr.types);
    return nbr;
}


bool Foam::swimOversetStencil::inStencilAcross
(
    const label facei,
    const neighbourCells& nbr
) const
{
    return
        isA<processorPolyPatch>
        (
            mesh_.boundaryMesh()[mesh_.boundaryMesh().whichPatch(facei)]
        )
     && nbr.types[facei - mesh_.nInternalFaces()] != HOLE;
}


bool Foam::swimOversetStencil::solvedAcross
(
    const label facei,
    const neighbourCells& nbr
) const
{
    return
        inStencilAcross(facei, nbr)
     && nbr.types[facei - mesh_.nInternalFaces()] == CALCULATED;
}


bool Foam::swimOversetStencil::canDonate
(
    const label celli,
    const neighbourCells& nbr
) const
{
    if (inStencil(celli))
    {
        return true;
    }
    const labelList& own = mesh_.faceOwner();
    const labelList& nei = mesh_.faceNeighbour();
    for (const label facei : mesh_.cells()[celli])
    {
        if (mesh_.isInternalFace(facei))
        {
            const label cellj = own[facei] == celli ? nei[facei] : own[facei];
            if (inStencil(cellj))
            {
                return true;
            }
        }
        else if (inStencilAcross(facei, nbr))
        {
            return true;
        }
    }
    return false;
}


Foam::label Foam::swimOversetStencil::searchDonors
(
    const acceptorLists& all,
    const neighbourCells& nbr,
    PstreamBuffers& candBufs
)
{
    List<boundBox> zoneBb(nZones_);
    forAll(zoneBb, zonei)
    {
        zoneBb[zonei] = boundBox(mesh_.points(), zonePoints_[zonei], false);
        if (zoneBb[zonei].valid())
        {
            zoneBb[zonei].inflate(1e-6);
        }
    }

    List<Map<label>> newLastDonor(nZones_);
    label nTracked = 0;
    for (label proci = 0; proci < Pstream::nProcs(); ++proci)
    {
        const pointField& pts = all.points[proci];
        const labelList& zones = all.zones[proci];
        DynamicList<label> found;
        DynamicList<donorCandidate> cands;
        forAll(pts, k)
        {
            const label acceptorGlobal = all.cells[proci][k];
            donorCandidate best;
            for (label zonei = 0; zonei < nZones_; ++zonei)
            {
                if (zonei == zones[k])
                {
                    continue;
                }
                const label celli = findDonor
                (
                    zonei, pts[k], acceptorGlobal, zoneBb[zonei], nTracked
                );
                if (celli >= 0)
                {
                    newLastDonor[zonei].insert(acceptorGlobal, celli);
                }
                if (celli >= 0 && canDonate(celli, nbr))
                {
                    const donorCandidate c = candidate(zonei, celli, pts[k]);
                    if (donorCandidate::better(c, best))
                    {
                        best = c;
                    }
                }
            }
            if (best.valid())
            {
                found.append(k);
                cands.append(best);
            }
        }
        // Always send (possibly nothing): every receive then has data
        UOPstream os(proci, candBufs);
        os << found << cands;
    }
    lastDonor_.transfer(newLastDonor);
    return nTracked;
}


Foam::List<Foam::donorCandidate> Foam::swimOversetStencil::bestDonors
(
    PstreamBuffers& candBufs,
    const label nAcceptors
) const
{
    candBufs.finishedSends();
    List<donorCandidate> best(nAcceptors);
    for (label proci = 0; proci < Pstream::nProcs(); ++proci)
    {
        UIPstream is(proci, candBufs);
        labelList found;
        List<donorCandidate> cands;
        is >> found >> cands;
        forAll(found, i)
        {
            donorCandidate::combineOp()(best[found[i]], cands[i]);
        }
    }
    return best;
}


bool Foam::swimOversetStencil::keepSurfaceAcceptors
(
    const labelList& acceptors,
    const List<donorCandidate>& best,
    labelList& kept
)
{
    // A hole's acceptor layer must take its values from cells that solve:
    // where a thin part of a body (a fin tip) reaches to about a cell from
    // its block's outer fringe, the layer round the cells its surface
    // passes through lies over the block's own acceptors, and the two
    // fringes interpolate from each other (on the cownose ray's default
    // block a loop with gain 1.1: the linear solvers diverge in the first
    // step). The surface holes within nLayers face neighbours of such an
    // acceptor stay acceptors, as with surfaceCells acceptor
    const labelList& own = mesh_.faceOwner();
    const labelList& nei = mesh_.faceNeighbour();
    const label nInternal = mesh_.nInternalFaces();

    labelList front(mesh_.nCells(), 0);
    forAll(best, k)
    {
        if (!best[k].valid() || best[k].fringe)
        {
            front[acceptors[k]] = 1;
        }
    }
    DynamicList<label> newlyKept;
    for (label l = 0; l < nLayers_; ++l)
    {
        labelList nbrFront;
        syncTools::swapBoundaryCellList(mesh_, front, nbrFront);
        labelList next(mesh_.nCells(), 0);
        auto reach = [&](const label celli)
        {
            if (surfaceHoleCells_.test(celli) && cellTypes_[celli] == HOLE)
            {
                if (surfaceAcceptors_.set(celli))
                {
                    newlyKept.append(celli);
                }
            }
            else if (cellTypes_[celli] == INTERPOLATED)
            {
                next[celli] = 1;
            }
        };
        for (label facei = 0; facei < nInternal; ++facei)
        {
            if (front[own[facei]])
            {
                reach(nei[facei]);
            }
            if (front[nei[facei]])
            {
                reach(own[facei]);
            }
        }
        for (label facei = nInternal; facei < mesh_.nFaces(); ++facei)
        {
            const label patchi = mesh_.boundaryMesh().whichPatch(facei);
            if
            (
                mesh_.boundaryMesh()[patchi].coupled()
             && nbrFront[facei - nInternal]
            )
            {
                reach(own[facei]);
            }
        }
        front.transfer(next);
    }
    kept.transfer(newlyKept);
    return returnReduce(kept.size(), sumOp<label>()) > 0;
}


Foam::label Foam::swimOversetStencil::handleOrphans
(
    const labelList& acceptors,
    const List<donorCandidate>& best
)
{
    DynamicList<label> orphans;
    forAll(best, k)
    {
        if (!best[k].valid())
        {
            orphans.append(k);
        }
    }
    const label nOrphans = returnReduce(orphans.size(), sumOp<label>());
    if (nOrphans)
    {
        List<pointField> where(Pstream::nProcs());
        where[Pstream::myProcNo()] = pointField
        (
            mesh_.cellCentres(),
            labelList(UIndirectList<label>(acceptors, orphans))
        );
        Pstream::gatherList(where);
        const pointField all(ListListOps::combine<pointField>
        (
            where, accessOp<pointField>()
        ));
        const label nShow = min(all.size(), label(10));
        if (stopOnOrphans_)
        {
            FatalIOErrorInFunction(dict_)
                << "At time " << mesh_.time().timeName() << ", " << nOrphans
                << " acceptor cells have no donor in any other zone, at"
                << " (first " << nShow << ") " << SubList<point>(all, nShow)
                << nl << "    An overset block must cover the cells round"
                << " the holes its body cuts, and its own outer acceptors"
                << " must lie inside another zone. Check that the block"
                << " reaches beyond the body and stays in the background;"
                << " or set stopOnOrphans false to run on with these cells"
                << " solved as ordinary cells." << exit(FatalIOError);
        }
        WarningInFunction
            << "At time " << mesh_.time().timeName() << ", " << nOrphans
            << " acceptor cells have no donor and are solved as ordinary"
            << " cells, at (first " << nShow << ") "
            << SubList<point>(all, nShow) << endl;
        for (const label k : orphans)
        {
            cellTypes_[acceptors[k]] = CALCULATED;
        }
    }
    return nOrphans;
}


void Foam::swimOversetStencil::buildStencils
(
    const List<donorCandidate>& best,
    const neighbourCells& nbr,
    PstreamBuffers& stencilBufs
) const
{
    const label nProcs = Pstream::nProcs();
    const pointField& C = mesh_.cellCentres();
    const labelList& own = mesh_.faceOwner();
    const labelList& nei = mesh_.faceNeighbour();

    PstreamBuffers reqBufs(Pstream::commsTypes::nonBlocking);
    {
        List<DynamicList<label>> reqAcceptor(nProcs), reqCell(nProcs);
        forAll(best, k)
        {
            if (best[k].valid())
            {
                reqAcceptor[best[k].proc].append(k);
                reqCell[best[k].proc].append(best[k].cell);
            }
        }
        forAll(reqAcceptor, proci)
        {
            UOPstream os(proci, reqBufs);
            os << reqAcceptor[proci] << reqCell[proci];
        }
    }
    reqBufs.finishedSends();

    for (label proci = 0; proci < nProcs; ++proci)
    {
        labelList reqAcceptor, reqCell;
        {
            UIPstream is(proci, reqBufs);
            is >> reqAcceptor >> reqCell;
        }
        List<labelList> ids(reqCell.size());
        List<pointList> pts(reqCell.size());
        forAll(reqCell, i)
        {
            const label celli = reqCell[i];
            DynamicList<label> id;
            DynamicList<point> pt;
            if (inStencil(celli))
            {
                id.append(nbr.globalIds[celli]);
                pt.append(C[celli]);
            }
            // The solved face neighbours; where there are none and the
            // donor cell does not solve either (a fringe over a fringe,
            // as a block leaves its background), the other face
            // neighbours that may be in a stencil
            auto addNeighbours = [&](const bool solvedOnly)
            {
                for (const label facei : mesh_.cells()[celli])
                {
                    if (mesh_.isInternalFace(facei))
                    {
                        const label cellj =
                            own[facei] == celli ? nei[facei] : own[facei];
                        if (solvedOnly ? solved(cellj) : inStencil(cellj))
                        {
                            id.append(nbr.globalIds[cellj]);
                            pt.append(C[cellj]);
                        }
                    }
                    else if
                    (
                        solvedOnly
                      ? solvedAcross(facei, nbr)
                      : inStencilAcross(facei, nbr)
                    )
                    {
                        const label bFacei = facei - mesh_.nInternalFaces();
                        id.append(nbr.ids[bFacei]);
                        pt.append(nbr.centres[bFacei]);
                    }
                }
            };
            const label nDonorCell = id.size();
            addNeighbours(true);
            if (!solved(celli) && id.size() == nDonorCell)
            {
                addNeighbours(false);
            }
            ids[i].transfer(id);
            pts[i].transfer(pt);
        }
        UOPstream os(proci, stencilBufs);
        os << reqAcceptor << ids << pts;
    }
    stencilBufs.finishedSends();
}


Foam::label Foam::swimOversetStencil::assembleWeights
(
    const labelList& acceptors,
    PstreamBuffers& stencilBufs
)
{
    const pointField& C = mesh_.cellCentres();
    if (cellStencil_.size() != mesh_.nCells())
    {
        cellStencil_.clear();
        cellInterpolationWeights_.clear();
        cellStencil_.setSize(mesh_.nCells());
        cellInterpolationWeights_.setSize(mesh_.nCells());
        cellInterpolationWeight_.setSize(mesh_.nCells());
        cellInterpolationWeight_ = 0;
    }
    else
    {
        // Only the last update's acceptors have a stencil and a weight
        for (const label celli : interpolationCells_)
        {
            cellStencil_[celli].clear();
            cellInterpolationWeights_[celli].clear();
            cellInterpolationWeight_[celli] = 0;
        }
    }
    label nFallback = 0;
    for (label proci = 0; proci < Pstream::nProcs(); ++proci)
    {
        UIPstream is(proci, stencilBufs);
        labelList reqAcceptor;
        List<labelList> ids;
        List<pointList> pts;
        is >> reqAcceptor >> ids >> pts;
        forAll(reqAcceptor, i)
        {
            const label celli = acceptors[reqAcceptor[i]];
            sortStencil(ids[i], pts[i]);
            if
            (
               !weightCalc_.weights
                (
                    C[celli], pts[i], cellInterpolationWeights_[celli]
                )
            )
            {
                ++nFallback;
            }
            cellStencil_[celli].transfer(ids[i]);
            cellInterpolationWeight_[celli] = 1;
        }
    }
    // The acceptors (in cell order) that are still interpolated (not
    // orphans made ordinary cells)
    DynamicList<label> interp(acceptors.size());
    for (const label celli : acceptors)
    {
        if (cellTypes_[celli] == INTERPOLATED)
        {
            interp.append(celli);
        }
    }
    interpolationCells_.transfer(interp);
    return nFallback;
}


Foam::scalar Foam::swimOversetStencil::updateStats::lap()
{
    const std::clock_t now = std::clock();
    const scalar dt = scalar(now - last)/CLOCKS_PER_SEC;
    last = now;
    return dt;
}


void Foam::swimOversetStencil::buildInterpolationMap(const globalIndex& gi)
{
    List<Map<label>> compactMap;
    cellInterpolationMap_.reset
    (
        new mapDistribute(gi, cellStencil_, compactMap)
    );
}


void Foam::swimOversetStencil::writeLog(const updateStats& stats) const
{
    label nHoles = 0;
    for (const label t : cellTypes_)
    {
        nHoles += (t == HOLE);
    }
    const labelList counts
    ({
        returnReduce(nHoles, sumOp<label>()),
        returnReduce(interpolationCells_.size(), sumOp<label>()),
        stats.nOrphans,
        returnReduce(stats.nTracked, sumOp<label>()),
        returnReduce(stats.nFallback, sumOp<label>()),
        stats.nSurfaceAcceptors
    });
    const scalarList times
    ({
        returnReduce(stats.holes, maxOp<scalar>()),
        returnReduce(stats.layers, maxOp<scalar>()),
        returnReduce(stats.search, maxOp<scalar>()),
        returnReduce(stats.exchange, maxOp<scalar>()),
        returnReduce(stats.weights, maxOp<scalar>())
    });

    Info<< "swimOverset: holes " << counts[0]
        << " acceptors " << counts[1]
        << " orphans " << counts[2]
        << " tracked " << counts[3]
        << " fallback weights " << counts[4]
        << " surface acceptors " << counts[5] << nl
        << "swimOverset: time [s] holes " << times[0]
        << " layers " << times[1]
        << " search " << times[2]
        << " exchange " << times[3]
        << " weights " << times[4]
        << endl;

    // The same numbers as a table, one row per update (master only)
    if (!countsFile_)
    {
        countsFile_.reset
        (
            new functionObjects::writeFile
            (
                mesh_, "swimOverset", "stencil", dictionary()
            )
        );
        if (countsFile_->writeToFile())
        {
            OFstream& os = countsFile_->file();
            countsFile_->writeHeader(os, "swimOverset stencil per update");
            countsFile_->writeCommented(os, "time [s]");
            for
            (
                const char* column :
                {
                    "holes", "acceptors", "orphans", "tracked", "fallback",
                    "surfaceAcceptors", "tHoles [s]", "tLayers [s]", "tSearch [s]",
                    "tExchange [s]", "tWeights [s]"
                }
            )
            {
                countsFile_->writeTabbed(os, column);
            }
            os  << endl;
        }
    }
    if (countsFile_->writeToFile())
    {
        OFstream& os = countsFile_->file();
        countsFile_->writeCurrentTime(os);
        for (const label n : counts)
        {
            os  << tab << n;
        }
        for (const scalar t : times)
        {
            os  << tab << t;
        }
        os  << endl;
    }
}


void Foam::swimOversetStencil::calculate()
{
    addProfiling(calculate, "swimOverset::calculate");
    updateStats stats;
    const globalIndex gi(mesh_.nCells());

    // 1. Holes (each zone's octree checked against its points once per
    // update)
    treeChecked_ = false;
    surfaceAcceptors_.reset();
    surfaceAcceptors_.resize(mesh_.nCells());
    addProfiling(holes, "swimOverset::holes");
    {
        surfaceSamples samples;
        const PtrList<closedSurfaceInside> surfaces =
            bodySurfaces(mesh_.points(), samples);
        cutHoles(surfaces, samples);
    }
    const labelList cutTypes(cellTypes_);
    stats.holes = stats.lap();
    endProfiling(holes);

    // 2.-3. Acceptor layers and donors; again, with surface holes turned
    // acceptors, while some hole's layer finds no solved donor
    labelList acceptors;
    List<donorCandidate> best;
    autoPtr<neighbourCells> nbrPtr;
    labelList kept;
    for (bool again = false; ; again = true)
    {
        addProfiling(layers, "swimOverset::layers");
        acceptors = markAcceptors(again ? &kept : nullptr);
        stats.layers += stats.lap();
        endProfiling(layers);
        if (checkSearch_ && !again)
        {
            checkSearch(cutTypes);
            stats.lap();
        }

        // Every processor searches every acceptor (few) in its zones
        addProfiling(donors, "swimOverset::donors");
        const acceptorLists all(gatherAcceptors(acceptors, gi));
        stats.exchange += stats.lap();

        nbrPtr.reset(new neighbourCells(swapNeighbours(gi)));
        PstreamBuffers candBufs(Pstream::commsTypes::nonBlocking);
        stats.nTracked = searchDonors(all, *nbrPtr, candBufs);
        stats.search += stats.lap();

        best = bestDonors(candBufs, acceptors.size());
        endProfiling(donors);
        if (!surfaceHoles_ || !keepSurfaceAcceptors(acceptors, best, kept))
        {
            break;
        }
        cellTypes_ = cutTypes;
        for (const label celli : surfaceAcceptors_)
        {
            cellTypes_[celli] = INTERPOLATED;
        }
    }
    stats.nSurfaceAcceptors =
        returnReduce(label(surfaceAcceptors_.count()), sumOp<label>());
    addProfiling(donors, "swimOverset::stencils");

    // 4. Orphans (solved as ordinary cells with stopOnOrphans false: they
    // may join stencils, seen so across processor faces too)
    stats.nOrphans = handleOrphans(acceptors, best);
    if (stats.nOrphans)
    {
        nbrPtr.reset(new neighbourCells(swapNeighbours(gi)));
    }
    const neighbourCells& nbr = *nbrPtr;

    // 5. The donor processors build the stencils
    PstreamBuffers stencilBufs(Pstream::commsTypes::nonBlocking);
    buildStencils(best, nbr, stencilBufs);
    stats.exchange += stats.lap();

    // 6. Weights at the acceptors' processor
    stats.nFallback = assembleWeights(acceptors, stencilBufs);
    stats.weights = stats.lap();
    endProfiling(donors);

    if (writeStencil_ && mesh_.time().writeTime())
    {
        writeStencilFile(gi);
    }
    buildInterpolationMap(gi);
    stats.exchange += stats.lap();

    if (log_)
    {
        writeLog(stats);
    }
}


Foam::labelList Foam::swimOversetStencil::bruteSurfaceCells
(
    const List<pointField>& samples,
    const pointField& points,
    const scalarList& zoneMove,
    const scalar grow
) const
{
    // Every cell's box at the current points (as the octrees hold them)
    // against every sample's box; the samples sorted by x only to skip
    // those that cannot meet a cell's box
    const bool current = &points == &mesh_.points();
    const vector d = vector::uniform(grow);
    labelList count(mesh_.nCells(), Zero);
    forAll(samples, bodyZone)
    {
        const pointField& pts = samples[bodyZone];
        labelList order(identity(pts.size()));
        std::sort
        (
            order.begin(), order.end(),
            [&](label a, label b) { return pts[a].x() < pts[b].x(); }
        );
        scalarList xs(pts.size());
        forAll(order, i)
        {
            xs[i] = pts[order[i]].x();
        }
        forAll(zoneCells_, zonei)
        {
            if (zonei == bodyZone)
            {
                continue;
            }
            for (const label celli : zoneCells_[zonei])
            {
                const boundBox cellBb
                (
                    mesh_.points(), mesh_.cellPoints()[celli], false
                );
                const treeBoundBox cellBox(cellBb);
                const auto first = std::lower_bound
                (
                    xs.begin(), xs.end(), cellBb.min().x() - 2*grow
                );
                for
                (
                    label i = label(first - xs.begin());
                    i < xs.size() && xs[i] <= cellBb.max().x() + 2*grow;
                    ++i
                )
                {
                    const point& p = pts[order[i]];
                    if
                    (
                        cellBox.overlaps(treeBoundBox(boundBox(p - d, p + d)))
                     && (
                            current || zoneMove[zonei] == 0
                          ? contains(celli, p)
                          : containsAt(celli, p, points)
                        )
                    )
                    {
                        ++count[celli];
                    }
                }
            }
        }
    }
    return count;
}


void Foam::swimOversetStencil::checkSearch(const labelList& cutTypes)
{
    const faceList& faces = mesh_.faces();
    const labelList& zoneID = this->zoneID();
    const pointField& C = mesh_.cellCentres();

    // The samples and triangles of every body face straight from the
    // patches (each point and edge of every face, shared ones repeated)
    auto fromPatches = [&]
    (
        const pointField& pts,
        List<pointField>& samples,
        PtrList<closedSurfaceInside>& surfaces
    )
    {
        const bool current = &pts == &mesh_.points();
        List<DynamicList<point>> s(nZones_), t(nZones_);
        forAll(bodyPatches_, i)
        {
            const polyPatch& pp = mesh_.boundaryMesh()[bodyPatches_[i]];
            const label zonei = bodyPatchZone_[i];
            forAll(pp, facei)
            {
                if (zoneID[pp.faceCells()[facei]] != zonei)
                {
                    continue;
                }
                const face& f = faces[pp.start() + facei];
                const point c =
                    current ? pp.faceCentres()[facei] : f.centre(pts);
                s[zonei].append(c);
                forAll(f, k)
                {
                    const point& a = pts[f[k]];
                    const point& b = pts[f.nextLabel(k)];
                    s[zonei].append(a);
                    s[zonei].append(0.5*(a + b));
                    t[zonei].append(a);
                    t[zonei].append(b);
                    t[zonei].append(c);
                }
            }
        }
        samples.setSize(nZones_);
        surfaces.setSize(nZones_);
        forAll(s, zonei)
        {
            samples[zonei] = gathered(pointField(std::move(s[zonei])));
            pointField tri(gathered(pointField(std::move(t[zonei]))));
            if (tri.size())
            {
                surfaces.set
                (
                    zonei, new closedSurfaceInside(std::move(tri), emptyDir_)
                );
            }
        }
    };

    // Distinct positions, sorted
    auto distinct = [](const pointField& pts)
    {
        List<point> sorted(pts);
        std::sort
        (
            sorted.begin(), sorted.end(),
            [](const point& a, const point& b)
            {
                return a.x() < b.x() || (a.x() == b.x()
                 && (a.y() < b.y() || (a.y() == b.y() && a.z() < b.z())));
            }
        );
        DynamicList<point> unique(sorted.size());
        for (const point& p : sorted)
        {
            if (unique.empty() || p != unique.last())
            {
                unique.append(p);
            }
        }
        return List<point>(std::move(unique));
    };

    auto differ = [&]
    (
        const std::string& what,
        const bitSet& fast,
        const bitSet& ref
    )
    {
        label n = 0, example = -1;
        for (label celli = 0; celli < mesh_.nCells(); ++celli)
        {
            if (fast.test(celli) != ref.test(celli))
            {
                ++n;
                example = celli;
            }
        }
        if (returnReduce(n, sumOp<label>()))
        {
            FatalErrorInFunction
                << "checkSearch: at time " << mesh_.time().timeName()
                << " the " << what.c_str() << " differ from the brute-force"
                << " search in " << returnReduce(n, sumOp<label>())
                << " cells"
                << (example >= 0 ? ", e.g. cell " : "")
                << (example >= 0 ? Foam::name(example) : word::null)
                << exit(FatalError);
        }
    };

    const scalar tiny = 1e-9*mesh_.bounds().mag();
    const pointField* pointSets[2] = {&mesh_.points(), &mesh_.oldPoints()};
    const bool moved = &mesh_.oldPoints() != &mesh_.points();
    for (label pass = 0; pass < (moved && refreshUncovered_ ? 2 : 1); ++pass)
    {
        const pointField& pts = *pointSets[pass];
        const std::string when(pass ? "start-of-step " : "");
        const char* whenText = pass ? "start-of-step " : "";

        // 1. The samples
        surfaceSamples fastSamples;
        List<pointField> refSamples;
        bodySurfaces(pts, fastSamples);
        PtrList<closedSurfaceInside> refSurfaces;
        fromPatches(pts, refSamples, refSurfaces);
        forAll(refSamples, zonei)
        {
            const pointField& fast = fastSamples.points[zonei];
            if (distinct(fast) != distinct(refSamples[zonei]))
            {
                FatalErrorInFunction
                    << "checkSearch: at time " << mesh_.time().timeName()
                    << " the " << whenText << "surface samples of zone "
                    << zonei << " (" << fast.size() << ") are not"
                    << " those of its body faces ("
                    << distinct(refSamples[zonei]).size() << " distinct)"
                    << exit(FatalError);
            }
        }

        // 2. The cells the samples lie in, and how many distinct samples
        // each holds (a query that misses one shows even where another
        // sample finds the cell)
        const scalarList& move = pass ? old_.zoneMove : scalarList();
        const scalar grow = (pass ? max(move) : 0) + tiny;
        forAll(refSamples, zonei)
        {
            refSamples[zonei] = pointField(distinct(refSamples[zonei]));
        }
        const labelList refCount
        (
            bruteSurfaceCells(refSamples, pts, move, grow)
        );
        // The fast search body by body: each (sample position, cell) once
        // (a point or edge on a processor boundary is a sample of each)
        labelList fastCount(mesh_.nCells(), Zero);
        forAll(fastSamples.points, bodyZone)
        {
            surfaceSamples one;
            one.points.setSize(nZones_);
            one.groupEnd.setSize(nZones_);
            one.points[bodyZone] = fastSamples.points[bodyZone];
            one.groupEnd[bodyZone] = fastSamples.groupEnd[bodyZone];
            DynamicList<label> sampleOf;
            const labelList hits(surfaceCells(one, pts, move, &sampleOf));
            List<Tuple2<label, point>> pairs(hits.size());
            forAll(hits, k)
            {
                pairs[k] = Tuple2<label, point>
                (
                    hits[k], one.points[bodyZone][sampleOf[k]]
                );
            }
            std::sort
            (
                pairs.begin(), pairs.end(),
                [](const Tuple2<label, point>& a, const Tuple2<label, point>& b)
                {
                    if (a.first() != b.first())
                    {
                        return a.first() < b.first();
                    }
                    const point& p = a.second();
                    const point& q = b.second();
                    return p.x() < q.x() || (p.x() == q.x()
                     && (p.y() < q.y() || (p.y() == q.y() && p.z() < q.z())));
                }
            );
            forAll(pairs, k)
            {
                if (k == 0 || pairs[k] != pairs[k - 1])
                {
                    ++fastCount[pairs[k].first()];
                }
            }
        }
        bitSet refCells(mesh_.nCells()), sameCount(mesh_.nCells()), all;
        forAll(refCount, celli)
        {
            refCells.set(celli, refCount[celli] > 0);
            sameCount.set(celli, refCount[celli] == fastCount[celli]);
        }
        all.resize(mesh_.nCells(), true);
        differ
        (
            when + "samples found in the cells", sameCount, all
        );

        if (pass == 0)
        {
            // 3. The holes cutHoles gave: centres inside a body, then the
            // cells holding a sample
            bitSet fastHoles(mesh_.nCells()), refHoles(mesh_.nCells());
            forAll(cutTypes, celli)
            {
                fastHoles.set(celli, cutTypes[celli] == HOLE);
                bool hole = false;
                forAll(refSurfaces, bodyZone)
                {
                    if (bodyZone == zoneID[celli] || !refSurfaces.set(bodyZone))
                    {
                        continue;
                    }
                    const closedSurfaceInside& surf = refSurfaces[bodyZone];
                    const treeBoundBox cellBb
                    (
                        boundBox(mesh_.points(), mesh_.cellPoints()[celli], false)
                    );
                    hole = hole
                     || (
                            cellBb.overlaps(treeBoundBox(surf.bounds()))
                         && surf.bounds().contains(C[celli])
                         && surf.inside(C[celli])
                        );
                }
                if
                (
                    !hole && refCells.test(celli) && surfaceHoles_
                 && !surfaceAcceptors_.test(celli)
                )
                {
                    hole = true;
                }
                refHoles.set(celli, hole);
            }
            differ("holes", fastHoles, refHoles);
            continue;
        }

        // 4. The uncovered cells: not holes now, and holding a sample of
        // the old surface or with the old centre inside an old body
        const scalar maxMove = max(move);
        bitSet refUncovered(mesh_.nCells());
        forAll(cutTypes, celli)
        {
            if (cutTypes[celli] == HOLE)
            {
                continue;
            }
            const label zonei = zoneID[celli];
            bool was = surfaceHoles_ && refCells.test(celli);
            const treeBoundBox cellBb
            (
                boundBox(mesh_.points(), mesh_.cellPoints()[celli], false)
            );
            bool nearOld = false;
            forAll(refSurfaces, bodyZone)
            {
                if (bodyZone == zonei || !refSurfaces.set(bodyZone))
                {
                    continue;
                }
                boundBox near(refSurfaces[bodyZone].bounds());
                near.min() -= vector::uniform(maxMove);
                near.max() += vector::uniform(maxMove);
                nearOld = nearOld || cellBb.overlaps(treeBoundBox(near));
            }
            if (!was && nearOld)
            {
                const point c =
                    move[zonei] > 0
                  ? cellCentre(celli, mesh_.oldPoints())
                  : C[celli];
                forAll(refSurfaces, bodyZone)
                {
                    if (bodyZone == zonei || !refSurfaces.set(bodyZone))
                    {
                        continue;
                    }
                    const closedSurfaceInside& surf = refSurfaces[bodyZone];
                    was = was || (surf.bounds().contains(c) && surf.inside(c));
                }
            }
            refUncovered.set(celli, was);
        }
        differ("uncovered cells", uncovered_, refUncovered);
    }
}


void Foam::swimOversetStencil::writeStencilFile(const globalIndex& gi) const
{
    // One file per processor: acceptor cell, then (processor, cell, weight)
    // of each donor, in this processor's numbering (a test maps them to the
    // undecomposed mesh through cellProcAddressing)
    const fileName dir
    (
        mesh_.time().globalPath()/"postProcessing"/"swimOverset"
       /mesh_.time().timeName()
    );
    mkDir(dir);
    OFstream os
    (
        dir/(Pstream::parRun()
          ? word("processor" + Foam::name(Pstream::myProcNo()))
          : word("serial"))
    );
    os.precision(17);
    os  << "# acceptorCell nDonors (donorProc donorCell weight)..." << nl;
    for (const label celli : interpolationCells_)
    {
        const labelList& st = cellStencil_[celli];
        const scalarList& w = cellInterpolationWeights_[celli];
        os  << celli << ' ' << st.size();
        forAll(st, i)
        {
            const label proci = gi.whichProcID(st[i]);
            os  << ' ' << proci << ' ' << gi.toLocal(proci, st[i])
                << ' ' << w[i];
        }
        os  << nl;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::swimOversetStencil::swimOversetStencil
(
    const fvMesh& mesh,
    const checkedDict& dict,
    const bool doUpdate
)
:
    cellCellStencil(mesh),
    dict_(dict),
    nLayers_(dict.getOrDefault<label>("nLayers", 1)),
    holeCuttingPatchNames_
    (
        dict.getOrDefault<wordRes>("holeCuttingPatches", wordRes())
    ),
    refreshUncovered_(dict.getOrDefault<bool>("refreshUncovered", true)),
    surfaceHoles_(readSurfaceCells(dict)),
    stopOnOrphans_(dict.getOrDefault<bool>("stopOnOrphans", true)),
    tracking_(dict.getOrDefault<bool>("tracking", true)),
    checkTracking_(dict.getOrDefault<bool>("checkTracking", false)),
    checkSearch_(dict.getOrDefault<bool>("checkSearch", false)),
    log_(dict.getOrDefault<bool>("log", false)),
    writeStencil_(dict.getOrDefault<bool>("writeStencil", false)),
    weightCalc_
    (
        mesh.geometricD(),
        dict.getOrDefault<scalar>("maxCondition", 1e8),
        dict.getOrDefault<scalar>("maxWeight", 3)
    ),
    emptyDir_(-1),
    nZones_(0),
    cellTypes_(mesh.nCells(), CALCULATED),
    cellInterpolationWeight_(mesh.nCells(), Zero)
{
    nonInterpolatedFields_.insert("cellTypes");

    if (nLayers_ < 1 || nLayers_ > 4)
    {
        FatalIOErrorInFunction(dict)
            << "nLayers " << nLayers_ << " is out of range: 1 to 4 acceptor"
            << " layers (1 for v1912's overset discretisation)."
            << exit(FatalIOError);
    }
    const scalar maxCondition = dict.getOrDefault<scalar>("maxCondition", 1e8);
    const scalar maxWeight = dict.getOrDefault<scalar>("maxWeight", 3);
    if (maxCondition < 1)
    {
        FatalIOErrorInFunction(dict)
            << "maxCondition " << maxCondition << " must be at least 1."
            << exit(FatalIOError);
    }
    if (maxWeight < 1)
    {
        FatalIOErrorInFunction(dict)
            << "maxWeight " << maxWeight << " must be at least 1."
            << exit(FatalIOError);
    }
    if (mesh.nGeometricD() == 2)
    {
        for (direction d = 0; d < 3; ++d)
        {
            if (mesh.geometricD()[d] < 0)
            {
                emptyDir_ = d;
            }
        }
    }
    else if (mesh.nGeometricD() < 2)
    {
        FatalIOErrorInFunction(dict)
            << "swimOverset works on 2D and 3D meshes; this mesh has "
            << mesh.nGeometricD() << " geometric directions."
            << exit(FatalIOError);
    }

    // zoneID must exist: say what to do rather than fail in the read
    if (!mesh.foundObject<labelIOList>("zoneID"))
    {
        const word instance =
            mesh.time().findInstance(mesh.dbDir(), "zoneID", IOobject::READ_IF_PRESENT);
        IOobject io("zoneID", instance, mesh, IOobject::MUST_READ);
        if (!io.typeHeaderOk<volScalarField>(false))
        {
            FatalIOErrorInFunction(dict)
                << "swimOverset needs the cell field zoneID (0 in the"
                << " background, 1, 2, ... in the blocks) in "
                << mesh.time().timeName() << "/ or an earlier time; write it"
                << " with setFields or topoSet + setFields as the tutorials"
                << " do." << exit(FatalIOError);
        }
    }

    // Every entry is read above, 'method' by cellCellStencil::New; the
    // dictionary is shared with v1912's stencils, whose entries a case
    // keeps for when it selects one of them
    dict.accept
    ({
        "method", "searchBox", "searchBoxDivisions", "layerRelax",
        "tolerance"
    });
    dict.check();

    readZones();
    findBodyPatches();
    findBodyFaces();
    findOversetPatches();
    trees_.setSize(nZones_);
    boxQueries_.setSize(nZones_);
    treePoints_.setSize(nZones_);
    treeChecked_.setSize(nZones_, false);
    lastDonor_.setSize(nZones_);

    // Until the first update: no acceptors (the stencil's size is not the
    // mesh's, which v1912's interpolation reads as "nothing to interpolate")
    {
        labelListList noStencil;
        List<Map<label>> compactMap;
        cellInterpolationMap_.reset
        (
            new mapDistribute(globalIndex(mesh.nCells()), noStencil, compactMap)
        );
    }
    if (doUpdate)
    {
        update();
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::swimOversetStencil::update()
{
    calculate();
    return true;
}


void Foam::swimOversetStencil::stencilWeights
(
    const point& sample,
    const pointList& donorCcs,
    scalarList& weights
) const
{
    weightCalc_.weights(sample, donorCcs, weights);
}


// ************************************************************************* //
