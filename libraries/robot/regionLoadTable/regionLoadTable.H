/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Class
    Foam::regionLoadTable

Description
    The region loads a finRegionLoads function object wrote
    (postProcessing/<name>/<startTime>/regionLoads.dat), read back for the
    robot's motor analysis: the regions with their longitudinal and lateral
    ranges in the body frame (from the header), the moment point, and per
    time each region's force and moment (pressure plus viscous) about that
    point, in body-frame components (xi, eta, zeta).

    The columns are found by their names in the header, so the table does
    not depend on the column order. A file without the regions' header
    lines, with a column missing, a row of the wrong length or times that
    do not increase stops with the file, the line and what is wrong.

SourceFiles
    regionLoadTable.C

\*---------------------------------------------------------------------------*/

#ifndef regionLoadTable_H
#define regionLoadTable_H

#include "fileName.H"
#include "point.H"
#include "Pair.H"
#include "List.H"
#include "wordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class regionLoadTable
{
public:

    //- A region as the header describes it
    struct region
    {
        word name;

        //- Bounds along the body's longitudinal and lateral axes [m]
        Pair<scalar> longitudinal;
        Pair<scalar> lateral;

        label faces;
    };


private:

    // Private data

        fileName file_;

        List<region> regions_;

        point momentPoint_;

        List<scalar> times_;

        //- Per region, per time: force [N] and moment [N m]
        List<List<vector>> forces_;
        List<List<vector>> moments_;


    // Private Member Functions

        //- Linear interpolation of series at t (FatalError outside times)
        vector interpolate(const List<vector>& series, const scalar t) const;


public:

    // Constructors

        //- Read the file
        explicit regionLoadTable(const fileName& file);


    // Member Functions

        const fileName& file() const
        {
            return file_;
        }

        const List<region>& regions() const
        {
            return regions_;
        }

        wordList names() const;

        //- Index of the region, -1 if there is none of that name
        label find(const word& name) const;

        const point& momentPoint() const
        {
            return momentPoint_;
        }

        const List<scalar>& times() const
        {
            return times_;
        }

        //- Force (pressure + viscous) on region i at time t [N]
        vector force(const label i, const scalar t) const;

        //- Its moment about momentPoint() [N m]
        vector moment(const label i, const scalar t) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
