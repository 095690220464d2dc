/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Class
    Foam::swimOversetStencil

Description
    swimFoam's overset interpolation stencil (method swimOverset): holes cut
    by a geometric inside test against the bodies, donors tracked between
    steps, second-order least-squares weights, and donors chosen by geometry
    alone so every decomposition gives the same stencil.

    Per update (mesh motion):
    - Holes: a cell of one zone whose centre lies inside another zone's body
      (the closed surface of that zone's body patches, by ray parity,
      closedSurfaceInside) is a hole. Only the cells whose bounding boxes
      meet the body's (a box query in each zone's octree) are tested. The
      other cells that contain a sample of the body's surface (its faces'
      points, edge midpoints and centres; one box query per body face for
      its samples, cellBoxQuery) are holes too (surfaceCells hole,
      the default; acceptors with surfaceCells acceptor), but those within
      nLayers cells of an acceptor that finds no solved donor (where a thin
      part of a body reaches to its block's fringe, the two fringes would
      interpolate from each other): they stay acceptors, and the layers and
      donors are found again. Nothing else becomes a hole: there is no
      front walk, so a block that ends close to its body cannot flood the
      background.
    - Acceptors: nLayers layers of face neighbours around the holes and
      along every zone's overset patches (through processor faces too),
      and the cells that were holes at the start of the step (their old
      centres inside the old bodies) and are not holes now.
    - Donors: every acceptor is searched in every other zone. The search
      starts from the acceptor's donor of the previous update and walks
      through the faces towards the acceptor centre to the cell containing
      it (face-plane test to a small tolerance); where the walk fails (first
      update, a wall or processor boundary in the way) a search from scratch
      in the zone's octree (indexedOctree of treeDataCell, built once and
      rebuilt only when that zone has moved). Both end in the same cell: of
      the cells that contain the centre, the one donorCandidate's rule
      prefers. Among zones and processors the same rule decides: a solved
      cell before an acceptor or a hole (overlapping blocks' fringes do not
      interpolate from each other), then finer, then nearer, then the
      smaller centre coordinates.
    - Stencil: the donor cell (neither a hole nor a cell that was a hole
      at the start of the step) and its solved face neighbours (no other
      acceptor: an explicit interpolation, of nut or of the old-time
      fields, reads an acceptor's value from before the interpolation);
      where none is solved, donor cell included (a fringe over a fringe),
      its face neighbours that are neither holes nor were holes;
      weights by leastSquaresDonorWeights (exact for linear fields, inverse
      distance where the fit is ill-conditioned).
    - An acceptor without a donor (orphan) is counted and located in the
      log; by default the run stops.

    Nothing is stored between runs: a restart rebuilds the same stencil from
    the mesh.

    Model description: doc/overset.md.

Usage
    In system/fvSchemes, with the library loaded (controlDict
    libs (swimOverset); or motionSolverLibs (swimOverset) in
    constant/dynamicMeshDict):
    \verbatim
    oversetInterpolation
    {
        method          swimOverset;

        // Optional entries (defaults shown)
        nLayers         1;      // acceptor layers round holes and along
                                // overset patches (1 is what v1912's
                                // implicit overset discretisation needs)
        holeCuttingPatches ();  // patches (names or regexes) that cut holes;
                                // empty: every wall patch that encloses a
                                // body (fluid outside it)
        refreshUncovered true;  // a cell that was a hole at the start of
                                // the step and is not one now carries a
                                // hole's values: it is interpolated for
                                // this update and is in no donor stencil
                                // (doc/overset.md)
        surfaceCells    hole;   // the cells a body's surface passes
                                // through (a sample of its faces'
                                // points, edge midpoints or centres in
                                // them): holes, but those whose acceptor
                                // layer would find no solved donor (a fin
                                // tip near the block's fringe), which
                                // stay acceptors; or acceptor: all
                                // acceptors (more force noise)
        stopOnOrphans   true;   // stop when an acceptor has no donor
        tracking        true;   // start from last update's donors
        checkTracking   false;  // also search from scratch and compare
                                // (a test: stops on any difference)
        checkSearch     false;  // also find the surface samples, holes and
                                // uncovered cells by brute force (every
                                // cell against every sample of every body
                                // face) and compare (a test: stops on any
                                // difference)
        maxCondition    1e8;    // least-squares fallback limits
        maxWeight       3;
        log             false;  // counts and timing split per update, in
                                // the log and, on the master, in
                                // postProcessing/swimOverset/<startTime>/
                                // stencil.dat (columns time holes acceptors
                                // orphans tracked fallback tHoles tLayers
                                // tSearch tExchange tWeights)
        writeStencil    false;  // at write times, the stencil per processor
                                // in postProcessing/swimOverset/<time>/
    }
    \endverbatim
    The cell field zoneID (0, 1, ... per mesh zone) must exist, as for every
    v1912 stencil.

SourceFiles
    swimOversetStencil.C

\*---------------------------------------------------------------------------*/

#ifndef swimOversetStencil_H
#define swimOversetStencil_H

#include "cellCellStencil.H"
#include "checkedDict.H"
#include "closedSurfaceInside.H"
#include "cellBoxQuery.H"
#include "leastSquaresDonorWeights.H"
#include "donorCandidate.H"
#include "indexedOctree.H"
#include "treeDataCell.H"
#include "wordRes.H"
#include "Map.H"
#include "edgeList.H"
#include "globalIndex.H"
#include "bitSet.H"
#include "PstreamBuffers.H"
#include "writeFile.H"
#include <ctime>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class swimOversetStencil
:
    public cellCellStencil
{
public:



private:

    // Private data

        const dictionary dict_;

        // Settings

            label nLayers_;
            wordRes holeCuttingPatchNames_;
            bool refreshUncovered_;
            bool surfaceHoles_;
            bool stopOnOrphans_;
            bool tracking_;
            bool checkTracking_;
            bool checkSearch_;
            bool log_;
            bool writeStencil_;

            //- With log: postProcessing/swimOverset/<startTime>/stencil.dat
            //  (opened at the first update, master only)
            mutable autoPtr<functionObjects::writeFile> countsFile_;
            leastSquaresDonorWeights weightCalc_;
            label emptyDir_;


        // Topology (set once)

            label nZones_;

            //- Cells of each zone (local)
            labelListList zoneCells_;

            //- Points of each zone (local)
            labelListList zonePoints_;

            //- Body patches cutting holes, and the zone each belongs to
            labelList bodyPatches_;
            labelList bodyPatchZone_;

            //- Overset patches (acceptor seeds)
            labelList oversetPatches_;

            //- Per zone: its body's local faces and the sources of its
            //  surface samples (each face's centre, and the points and
            //  edges first met at that face: each point and edge once per
            //  processor), grouped by face
            struct bodyTopology
            {
                labelList faces;
                labelList points;
                edgeList edges;

                //- Per face: the end of its points and of its edges
                labelList pointEnd;
                labelList edgeEnd;
                label nTriangles = 0;
            };
            List<bodyTopology> bodies_;


        // Search state

            //- Octree of each zone's cells, with the points it was built on
            PtrList<indexedOctree<treeDataCell>> trees_;
            List<pointField> treePoints_;

            //- Box queries in each zone's octree (rebuilt with it)
            PtrList<cellBoxQuery> boxQueries_;

            //- Has this update checked the zone's octree against the points?
            boolList treeChecked_;

            //- Cells that were holes at the start of the step and are not
            //  now (refreshUncovered)
            bitSet uncovered_;

            //- The bodies at the start of the step (refreshUncovered)
            struct
            {
                //- Each zone's body surface at the old points
                PtrList<closedSurfaceInside> surfaces;

                //- The cells the old surfaces passed through (surfaceCells
                //  hole)
                bitSet surfaceCells;

                //- Each zone's largest point displacement in the step
                scalarList zoneMove;
            } old_;

            //- Cells that are holes only because a body's surface passes
            //  through them (surfaceCells hole)
            bitSet surfaceHoleCells_;

            //- Cells a body's surface passes through that stay acceptors
            //  in this update: their acceptor layer has no solved donor
            bitSet surfaceAcceptors_;

            //- Per zone: acceptor (global cell) -> last local donor cell
            List<Map<label>> lastDonor_;


        // Result

            labelList cellTypes_;
            labelList interpolationCells_;
            autoPtr<mapDistribute> cellInterpolationMap_;
            labelListList cellStencil_;
            List<scalarList> cellInterpolationWeights_;
            scalarList cellInterpolationWeight_;


    // Private classes (data passed between the phases of an update)

        //- Each zone's surface samples, gathered from every processor, in
        //  groups of one body face each (its centre, and the points and
        //  edge midpoints first met at it)
        struct surfaceSamples
        {
            //- Per zone: the samples
            List<pointField> points;

            //- Per zone: the end of each group in points
            List<labelList> groupEnd;
        };

        //- Every processor's acceptors, the same on every processor
        struct acceptorLists
        {
            //- Acceptor centres, per processor
            List<pointField> points;

            //- Acceptor zones, per processor
            List<labelList> zones;

            //- Acceptor global cells, per processor
            List<labelList> cells;
        };

        //- The cells across this processor's processor faces
        struct neighbourCells
        {
            //- Global cell of every local cell
            labelList globalIds;

            //- Per boundary face: the global cell across it
            labelList ids;

            //- Per boundary face: the type of the cell across it (HOLE for
            //  every cell that may not be a donor cell)
            labelList types;

            //- Per boundary face: the centre of the cell across it
            pointField centres;
        };

        //- Counts and processor times [s] of one update (printed with log)
        struct updateStats
        {
            label nOrphans = 0;
            label nTracked = 0;
            label nFallback = 0;
            label nSurfaceAcceptors = 0;
            scalar holes = 0;
            scalar layers = 0;
            scalar search = 0;
            scalar exchange = 0;
            scalar weights = 0;

            //- Processor time at the last lap
            std::clock_t last = std::clock();

            //- Processor time [s] since the last lap, with microsecond
            //  resolution (cpuTime ticks at 100 Hz)
            scalar lap();
        };


    // Private Member Functions

        //- surfaceCells: hole (true, the default) or acceptor
        static bool readSurfaceCells(const checkedDict& dict);

        void readZones();
        void findBodyPatches();

        //- Sets bodies_ from the body patches
        void findBodyFaces();
        void findOversetPatches();

        //- Body surfaces of every zone (gathered from all processors) and
        //  their samples (faces' points, edge midpoints and centres)
        PtrList<closedSurfaceInside> bodySurfaces
        (
            const pointField& points,
            surfaceSamples& samples
        ) const;

        //- The local points of every processor, in processor order (the
        //  local ones moved in)
        static pointField gathered(pointField&& local);

        //- The local group ends of every processor, in processor order
        //  (shifted by the samples of the processors before)
        static labelList gatheredEnds(const labelList& localEnds);

        //- checkSearch: the samples of the bodies' faces, the cells they
        //  pass through, the holes (cutTypes: the cell types cutHoles
        //  gave) and the uncovered cells, found again from the patches by
        //  loops over every cell and sample; stops on any difference
        void checkSearch(const labelList& cutTypes);

        //- checkSearch: per cell of the zones but each body's own, the
        //  samples whose box grown by grow meets the cell's box (at the
        //  current points) and that the cell contains (at the points), by
        //  loops over every cell
        labelList bruteSurfaceCells
        (
            const List<pointField>& samples,
            const pointField& points,
            const scalarList& zoneMove,
            const scalar grow
        ) const;

        //- A cell's centre for other points of the mesh (the old ones)
        point cellCentre(const label celli, const pointField& points) const;

        //- Cells that were holes at the start of the step and are ordinary
        //  cells now become acceptors for this update (sets old_)
        void refreshUncovered();

        //- The same after the surface holes in kept turned acceptors
        //  (the uncovered cells found before, and of the kept ones those
        //  that were holes)
        void refreshUncovered(const labelList& kept);

        //- Was the cell a hole at the start of the step? (old_)
        bool wasHole(const label celli) const;

        //- The cells of every zone but skipZone whose bounding box meets bb
        //  (each zone's octree), appended to cells
        void cellsNear
        (
            const boundBox& bb,
            const label skipZone,
            DynamicList<label>& cells
        );

        //- The cells of the zones but a body's own that contain a sample of
        //  that body's surface, once per sample they contain, at the points
        //  (current or old; zoneMove: each zone's largest displacement in
        //  the step, for the old points); sampleOf: the sample of each
        labelList surfaceCells
        (
            const surfaceSamples& samples,
            const pointField& points,
            const scalarList& zoneMove,
            DynamicList<label>* sampleOf = nullptr
        );

        //- Holes: the cells whose centre is inside another zone's body;
        //  the other cells that contain a sample of its surface are holes
        //  too (surfaceCells hole, but those in surfaceAcceptors_) or
        //  acceptors
        void cutHoles
        (
            const PtrList<closedSurfaceInside>& surfaces,
            const surfaceSamples& samples
        );

        //- Does the cell at the points contain p? (contains() for points
        //  other than the current ones)
        bool containsAt
        (
            const label celli,
            const point& p,
            const pointField& points
        ) const;

        //- May the cell be a donor stencil's donor cell? (neither a hole
        //  nor a cell that was a hole at the start of the step)
        bool inStencil(const label celli) const
        {
            return cellTypes_[celli] != HOLE && !uncovered_.test(celli);
        }

        //- Is the cell solved? (a donor cell's stencil takes its solved
        //  face neighbours: an explicit interpolation, of nut or of the
        //  old-time fields, reads an acceptor's value from before the
        //  interpolation, not its interpolated one; and never a cell that
        //  was a hole at the start of the step, as across processor faces)
        bool solved(const label celli) const
        {
            return cellTypes_[celli] == CALCULATED && inStencil(celli);
        }
        void addLayers();

        //- Length scale of a cell (for the containment tolerance)
        scalar cellLength(const label celli) const;

        //- Largest signed distance of p beyond cell's face planes, and the
        //  face where it occurs
        scalar outside(const label celli, const point& p, label& facei) const;

        //- Does the cell contain p to the tolerance?
        bool contains(const label celli, const point& p) const;

        //- The preferred cell, among celli and its point neighbours in the
        //  zone, that contains p (celli contains p)
        label canonical(const label celli, const point& p) const;

        //- Walk from a start cell towards p; -1 if the walk fails
        label walk(label celli, const point& p) const;

        //- The zone's octree, rebuilt if the zone has moved
        const indexedOctree<treeDataCell>& tree(const label zonei);

        //- Search from scratch in a zone: the preferred containing cell
        label searchScratch(const label zonei, const point& p);

        //- The local donor key cell for p in a zone (-1: none here)
        label findDonor
        (
            const label zonei,
            const point& p,
            const label acceptorGlobal,
            const boundBox& zoneBb,
            label& nTracked
        );

        donorCandidate candidate
        (
            const label zonei,
            const label celli,
            const point& p
        ) const;

        //- Acceptor phase: adds the layers round the holes and overset
        //  patches and the uncovered cells (refreshUncovered; again after
        //  the surface holes in kept turned acceptors) to the holes in
        //  cellTypes_; gives the local acceptor cells
        labelList markAcceptors(const labelList* kept);

        //- Exchange phase: takes the local acceptors; gives every
        //  processor's acceptors (centres, zones, global cells)
        acceptorLists gatherAcceptors
        (
            const labelList& acceptors,
            const globalIndex& gi
        ) const;

        //- Exchange phase: takes cellTypes_ and uncovered_; gives the
        //  global cell, stencil type and centre across each processor face
        neighbourCells swapNeighbours(const globalIndex& gi) const;

        //- Is the cell across a boundary face a processor neighbour that
        //  may be in a donor stencil?
        bool inStencilAcross
        (
            const label facei,
            const neighbourCells& nbr
        ) const;

        //- Is the cell across a boundary face a processor neighbour that
        //  is solved?
        bool solvedAcross
        (
            const label facei,
            const neighbourCells& nbr
        ) const;

        //- May a donor cell donate: it, or one of its face neighbours, may
        //  be in a stencil (a hole cell donates through its neighbours)
        bool canDonate(const label celli, const neighbourCells& nbr) const;

        //- Search phase: takes every processor's acceptors; sends each
        //  processor the best local donor of its acceptors (into
        //  candBufs, not yet finished) and updates lastDonor_; gives the
        //  number of tracked donors
        label searchDonors
        (
            const acceptorLists& all,
            const neighbourCells& nbr,
            PstreamBuffers& candBufs
        );

        //- Exchange phase: finishes candBufs; gives the best donor of
        //  every local acceptor over all processors (invalid: none)
        List<donorCandidate> bestDonors
        (
            PstreamBuffers& candBufs,
            const label nAcceptors
        ) const;

        //- Check of the holes (surfaceCells hole): takes the acceptors and
        //  their best donors; the surface holes within nLayers face
        //  neighbours of an acceptor without a solved donor (none, or an
        //  acceptor or hole of the other zone, as where a thin part of a
        //  body reaches to the block's fringe) join surfaceAcceptors_;
        //  gives whether any did on any processor
        bool keepSurfaceAcceptors
        (
            const labelList& acceptors,
            const List<donorCandidate>& best,
            labelList& kept
        );

        //- Orphan phase: takes the acceptors and their donors; reports the
        //  acceptors without a donor and stops (stopOnOrphans) or makes
        //  them CALCULATED; gives their global number
        label handleOrphans
        (
            const labelList& acceptors,
            const List<donorCandidate>& best
        );

        //- Exchange phase: takes the best donors; each donor processor
        //  builds the stencils (donor cell and its solved face neighbours,
        //  or where none solves its other neighbours in a stencil,
        //  global cells and centres) and sends them back in stencilBufs
        //  (finished)
        void buildStencils
        (
            const List<donorCandidate>& best,
            const neighbourCells& nbr,
            PstreamBuffers& stencilBufs
        ) const;

        //- Weights phase: takes the received stencils; sets cellStencil_,
        //  cellInterpolationWeights_, cellInterpolationWeight_ and
        //  interpolationCells_; gives the number of fallback weights
        label assembleWeights
        (
            const labelList& acceptors,
            PstreamBuffers& stencilBufs
        );

        //- Result phase: takes cellStencil_; sets cellInterpolationMap_
        //  (global cells to slots of the distributed field)
        void buildInterpolationMap(const globalIndex& gi);

        //- Prints the update's counts and processor times
        void writeLog(const updateStats& stats) const;

        //- The whole stencil calculation: the phases in turn
        void calculate();

        void writeStencilFile(const globalIndex& gi) const;

        //- No copy construct
        swimOversetStencil(const swimOversetStencil&) = delete;

        //- No copy assignment
        void operator=(const swimOversetStencil&) = delete;


public:

    //- Runtime type information
    TypeName("swimOverset");


    // Constructors

        //- Construct from mesh, the oversetInterpolation dictionary, and
        //  whether to calculate the stencil now
        swimOversetStencil
        (
            const fvMesh&,
            const checkedDict&,
            const bool update = true
        );


    //- Destructor
    virtual ~swimOversetStencil() = default;


    // Member Functions

        //- Recalculate the stencil for the current mesh
        virtual bool update();

        virtual const labelUList& cellTypes() const
        {
            return cellTypes_;
        }

        virtual const labelUList& interpolationCells() const
        {
            return interpolationCells_;
        }

        virtual const mapDistribute& cellInterpolationMap() const
        {
            return *cellInterpolationMap_;
        }

        virtual const labelListList& cellStencil() const
        {
            return cellStencil_;
        }

        virtual const List<scalarList>& cellInterpolationWeights() const
        {
            return cellInterpolationWeights_;
        }

        virtual const scalarList& cellInterpolationWeight() const
        {
            return cellInterpolationWeight_;
        }

        //- Least-squares weights for one acceptor
        virtual void stencilWeights
        (
            const point& sample,
            const pointList& donorCcs,
            scalarList& weights
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
