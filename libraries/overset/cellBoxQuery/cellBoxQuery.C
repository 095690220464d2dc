/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "cellBoxQuery.H"
#include "error.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cellBoxQuery::cellBoxQuery(const indexedOctree<treeDataCell>& tree)
:
    tree_(tree),
    stamp_(tree.shapes().size(), -1),
    query_(-1),
    leaf_(-1)
{}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

bool Foam::cellBoxQuery::inside
(
    const treeBoundBox& bb,
    const treeBoundBox& box
)
{
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (bb.min()[d] < box.min()[d] || bb.max()[d] > box.max()[d])
        {
            return false;
        }
    }
    return true;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cellBoxQuery::find
(
    const treeBoundBox& bb,
    DynamicList<label>& found
) const
{
    using tree = indexedOctree<treeDataCell>;
    const List<tree::node>& nodes = tree_.nodes();
    if (nodes.empty() || !nodes[0].bb_.overlaps(bb))
    {
        return;
    }
    if (query_ == labelMax)
    {
        stamp_ = -1;
        query_ = -1;
    }
    ++query_;

    const treeDataCell& shapes = tree_.shapes();
    if (leaf_ >= 0 && inside(bb, leafBb_))
    {
        // Each cell is in a leaf once
        for (const label shapei : tree_.contents()[leaf_])
        {
            if (shapes.overlaps(shapei, bb))
            {
                found.append(shapei);
            }
        }
        return;
    }
    stack_.clear();
    stack_.append(0);
    while (stack_.size())
    {
        const tree::node& nod = nodes[stack_.remove()];
        forAll(nod.subNodes_, octant)
        {
            const labelBits sub = nod.subNodes_[octant];
            if (tree::isNode(sub))
            {
                const label nodei = tree::getNode(sub);
                if (nodes[nodei].bb_.overlaps(bb))
                {
                    stack_.append(nodei);
                }
            }
            else if (tree::isContent(sub))
            {
                const treeBoundBox subBb(nod.bb_.subBbox(octant));
                if (!subBb.overlaps(bb))
                {
                    continue;
                }
                const label contenti = tree::getContent(sub);
                if (inside(bb, subBb))
                {
                    leaf_ = contenti;
                    leafBb_ = subBb;
                }
                for (const label shapei : tree_.contents()[contenti])
                {
                    if (stamp_[shapei] != query_ && shapes.overlaps(shapei, bb))
                    {
                        stamp_[shapei] = query_;
                        found.append(shapei);
                    }
                }
            }
        }
    }
}


// ************************************************************************* //
