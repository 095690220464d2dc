/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Class
    Foam::cellBoxQuery

Description
    The cells of an octree of cells (indexedOctree of treeDataCell, cached
    bounding boxes) whose bounding boxes meet a box: the set
    indexedOctree::findBox gives (as the octree's shape indices), in
    O(depth + cells in the leaves met).

    indexedOctree::findBox allocates and scans a hash set sized by the
    tree (a hundredth of its cells) for every query, so a query costs
    O(cells) however small its box; swimOversetStencil asks one per sample
    of a body's surface, thousands per update. Here the leaves that meet
    the box are visited from the tree's nodes, and a cell in several leaves
    is reported once through a stamp per cell that is kept between queries
    (no allocation per query). A box inside the leaf that held the last
    query's box is answered from that leaf alone (the tree put every cell
    whose box meets the leaf's in it): neighbouring samples of a surface
    skip the descent.

    Used by swimOversetStencil (see doc/overset.md).

SourceFiles
    cellBoxQuery.C

\*---------------------------------------------------------------------------*/

#ifndef cellBoxQuery_H
#define cellBoxQuery_H

#include "indexedOctree.H"
#include "treeDataCell.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class cellBoxQuery
{
    // Private data

        //- The octree (its cells' bounding boxes cached)
        const indexedOctree<treeDataCell>& tree_;

        //- Per octree shape: the query that reported it last
        mutable labelList stamp_;

        //- The current query's stamp
        mutable label query_;

        //- Nodes still to visit (kept between queries)
        mutable DynamicList<label> stack_;

        //- The last leaf that held a whole query box (-1: none), and its
        //  box: a box inside it meets the cells of that leaf only
        mutable label leaf_;
        mutable treeBoundBox leafBb_;


    // Private Member Functions

        //- Is bb inside box (boundaries included)?
        static bool inside(const treeBoundBox& bb, const treeBoundBox& box);


public:

    // Constructors

        //- Construct for an octree (kept by reference: rebuild the query
        //  with the tree). The octree must cache its cells' boxes.
        explicit cellBoxQuery(const indexedOctree<treeDataCell>& tree);


    // Member Functions

        //- Append to found the octree's shapes (indices into its
        //  treeDataCell's cellLabels) whose bounding box meets bb, each
        //  once, in no particular order
        void find(const treeBoundBox& bb, DynamicList<label>& found) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
