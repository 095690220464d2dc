/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Class
    Foam::cubicHermite

Description
    The cubic Hermite basis at u in [0, 1] and its u-derivative: a function
    interpolated on an interval of width dx from its values and derivatives
    at both ends (the inextensible midline's tables).

SourceFiles
    cubicHermite.H

\*---------------------------------------------------------------------------*/

#ifndef cubicHermite_H
#define cubicHermite_H

#include "scalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class cubicHermite
{
public:

    //- A function's values f0, f1 and derivatives f0x, f1x at both ends
    struct ends
    {
        scalar f0, f0x, f1, f1x;
    };


private:

    // Private data

        //- The four basis functions at u
        scalar h00_, h10_, h01_, h11_;

        //- Their u-derivatives
        scalar d00_, d10_, d01_, d11_;


public:

    // Constructors

        //- The basis at u in [0, 1]
        explicit cubicHermite(const scalar u)
        :
            h00_((2*u - 3)*u*u + 1),
            h10_(((u - 2)*u + 1)*u),
            h01_((3 - 2*u)*u*u),
            h11_((u - 1)*u*u),
            d00_(6*u*(u - 1)),
            d10_((3*u - 4)*u + 1),
            d01_(6*u*(1 - u)),
            d11_((3*u - 2)*u)
        {}


    // Member Functions

        //- Value from the ends' values and derivatives over a width dx
        scalar value(const ends& f, const scalar dx) const
        {
            return h00_*f.f0 + h01_*f.f1 + dx*(h10_*f.f0x + h11_*f.f1x);
        }

        //- Derivative of that value with respect to x
        scalar slope(const ends& f, const scalar dx) const
        {
            return (d00_*f.f0 + d01_*f.f1)/dx + d10_*f.f0x + d11_*f.f1x;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
