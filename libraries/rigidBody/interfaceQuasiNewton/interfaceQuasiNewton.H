/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Class
    Foam::interfaceQuasiNewton

Description
    Interface quasi-Newton iteration with an inverse Jacobian from a least
    squares model (IQN-ILS; Degroote et al. 2009) for the
    fixed point x = H(x) of a body-flow coupling within one time step: x is
    the body's generalized load guessed for the fluid solve (n components,
    scaled by the caller to be commensurate), H(x) = xTilde the load the
    fluid returns for it, r = xTilde - x the residual.

    Each evaluation k of the step adds the secant pair

        dr_k = r_k - r_{k-1},       dxTilde_k = xTilde_k - xTilde_{k-1}

    (the columns of V and W). The next guess is

        x_{k+1} = xTilde_k + W c,   c = argmin |V c + r_k|

    i.e. the part of r_k within the span of V is cancelled by the secant
    model of (dH/dx - I), the rest is a plain step. The first evaluation of
    a step, without pairs, takes the relaxed step x_1 = x_0 + omega_0 r_0.
    On a linear map H(x) = b - M x (any M with M + I nonsingular) the
    iteration is GMRES-like: x_k is exact once V spans R^n, i.e. after at
    most n + 1 evaluations, whatever the spectrum of M (plain iteration
    diverges for an eigenvalue of M above 1, as the added mass of a light
    body gives).

    The pairs of the last 'reuse' time steps are kept (newest first, behind
    the current step's): then the first evaluation of a step uses them
    instead of the relaxed step. Columns nearly dependent on newer ones
    (orthogonal part not above 'filter' times their norm, by modified
    Gram-Schmidt, newest first) are left out of the least squares, and no
    more than n are used; the least squares is solved by Eigen's
    Householder QR. The filter keeps the fluid's own iteration error (a
    flow not yet converged within the step) from being taken for a
    Jacobian: nearly parallel secant steps, their differences dominated by
    it, would give arbitrarily large coefficients c. A filter of 0 drops
    only exactly dependent columns (the n + 1 property above).

    The kept pairs are the state carried across time steps: write() and
    read() give it to a restart exactly (nothing when reuse is 0).

Usage
    The coupling dictionary (all entries optional):
    \verbatim
    coupling
    {
        initialRelaxation   0.1;    // omega_0 in (0, 1], default 0.1
        filter              1e-2;   // in [0, 1), default 1e-2
        reuse               0;      // time steps whose pairs are reused,
                                    // in [0, 100], default 0
    }
    \endverbatim

SourceFiles
    interfaceQuasiNewton.C

\*---------------------------------------------------------------------------*/

#ifndef interfaceQuasiNewton_H
#define interfaceQuasiNewton_H

#include "checkedDict.H"
#include "Ostream.H"

#include <Eigen/Dense>
#include <deque>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class interfaceQuasiNewton
{
public:

    //- A guess, load or residual
    typedef Eigen::VectorXd vectorType;

    //- The secant pairs of one time step, oldest first
    struct secantPairs
    {
        std::vector<vectorType> dr;
        std::vector<vectorType> dxTilde;
    };


private:

    // Private data

        //- omega_0 from the dictionary
        scalar initialRelaxation_;

        //- Relative orthogonal part at or below which a column is left out
        scalar filter_;

        //- Time steps whose pairs are kept
        label reuse_;

        //- Evaluations of the current time step
        label iterations_;

        //- Residual and fluid load of the last evaluation
        vectorType rLast_;
        vectorType xTildeLast_;

        //- Pairs of the current time step
        secantPairs current_;

        //- Pairs of the previous time steps, newest first
        std::deque<secantPairs> history_;

        //- Columns in the last least squares
        label columns_;


    // Private Member Functions

        //- The last reuse steps' pairs, the current one's included, newest
        //  step first
        std::deque<secantPairs> kept() const;

        //- The next guess from the secant pairs (none: the relaxed step)
        vectorType update(const vectorType& x, const vectorType& r);


public:

    //- Default of initialRelaxation
    static const scalar defaultInitialRelaxation;

    //- Default of filter
    static const scalar defaultFilter;

    //- Upper bound of reuse
    static const label maxReuse;


    // Constructors

        //- Construct from the coupling dictionary
        explicit interfaceQuasiNewton(const checkedDict& couplingDict);


    // Member Functions

        //- Start a time step: its pairs join the kept ones
        void newStep();

        //- The next guess from the guess x and the fluid load xTilde = H(x)
        //  it gave (both of one size throughout)
        vectorType next(const vectorType& x, const vectorType& xTilde);

        //- Evaluations (calls of next) in the current time step
        label iterations() const
        {
            return iterations_;
        }

        //- Secant pairs used by the last call of next
        label columns() const
        {
            return columns_;
        }

        scalar initialRelaxation() const
        {
            return initialRelaxation_;
        }

        scalar filter() const
        {
            return filter_;
        }

        label reuse() const
        {
            return reuse_;
        }

        //- Write the kept pairs as entries 'secantPairs' (nothing if reuse
        //  is 0); the stream's precision is the caller's
        void write(Ostream& os) const;

        //- Read the kept pairs (from write) and start a time step
        void read(const dictionary& dict);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
