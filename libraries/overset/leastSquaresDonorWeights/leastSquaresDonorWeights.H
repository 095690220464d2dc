/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Class
    Foam::leastSquaresDonorWeights

Description
    Interpolation weights of an overset acceptor from its donor cell centres:
    second order (exact for linear fields) by weighted least squares, with a
    bounded inverse-distance fallback.

    The linear fit phi(x) = a + g.(x - x_s) through the donors, each weighted
    by 1/(d^2 + (0.1 h)^2) (d its distance from the sample x_s, h the largest
    d) so near donors count most, gives phi(x_s) = a = sum_i w_i phi_i with
    w_i = omega_i [1, dx_i] M^-1 e_0, M = sum_i omega_i [1, dx_i][1, dx_i]^T.
    The weights sum to 1 and reproduce every linear field exactly. Only the
    mesh's geometric directions are fitted (2D: the empty direction is left
    out, the donors all lie in one plane of it).

    The fit is refused, and inverse-distance weights (each in [0, 1], sum 1)
    used instead, when there are fewer donors than unknowns, when M (in units
    of h) has a condition number above maxCondition, or when a weight's
    magnitude exceeds maxWeight (an extrapolating fit far outside its donors
    amplifies their noise).

    See doc/overset.md; unit-tested in tests/unit/leastSquaresDonorWeights.C.

SourceFiles
    leastSquaresDonorWeights.C

\*---------------------------------------------------------------------------*/

#ifndef leastSquaresDonorWeights_H
#define leastSquaresDonorWeights_H

#include "pointField.H"
#include "scalarList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class leastSquaresDonorWeights
{
    // Private data

        //- Which of x, y, z are fitted
        FixedList<bool, 3> active_;

        scalar maxCondition_;

        scalar maxWeight_;


    // Private Member Functions

        //- The fit with N unknowns (1 + the number of directions)
        template<int N>
        bool solve
        (
            const point& sample,
            const UList<point>& donors,
            const scalar h,
            const label dirs[3],
            scalarList& w
        ) const;


public:

    // Constructors

        //- Construct from the mesh's geometricD() (-1 marks an empty
        //  direction) and the fallback limits
        leastSquaresDonorWeights
        (
            const Vector<label>& geometricD,
            const scalar maxCondition = 1e8,
            const scalar maxWeight = 3
        );


    // Member Functions

        //- Weights of the donors for the sample point. Returns true for
        //  least-squares weights, false where the fallback was used.
        bool weights
        (
            const point& sample,
            const UList<point>& donors,
            scalarList& w
        ) const;

        //- Inverse-distance weights (a donor at the sample takes weight 1)
        static void inverseDistance
        (
            const point& sample,
            const UList<point>& donors,
            scalarList& w
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
