/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "outputColumns.H"
#include "IOmanip.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::outputColumns::writeHeader(Ostream& os) const
{
    os  << "# Columns:" << nl;
    forAll(columns_, i)
    {
        os  << "# " << setw(3) << i + 1 << "  " << columns_[i].name << " ["
            << columns_[i].unit << "]  " << columns_[i].description << nl;
    }
    os  << '#';
    for (const column& c : columns_)
    {
        os  << ' ' << c.name;
    }
    os  << nl;
}


// ************************************************************************* //
