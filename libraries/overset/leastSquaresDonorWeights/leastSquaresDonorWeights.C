/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "leastSquaresDonorWeights.H"
#include <Eigen/Dense>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::leastSquaresDonorWeights::leastSquaresDonorWeights
(
    const Vector<label>& geometricD,
    const scalar maxCondition,
    const scalar maxWeight
)
:
    active_({geometricD.x() > 0, geometricD.y() > 0, geometricD.z() > 0}),
    maxCondition_(maxCondition),
    maxWeight_(maxWeight)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::leastSquaresDonorWeights::inverseDistance
(
    const point& sample,
    const UList<point>& donors,
    scalarList& w
)
{
    w.setSize(donors.size());
    scalar dMax = 0;
    forAll(donors, i)
    {
        dMax = max(dMax, mag(donors[i] - sample));
    }
    // A donor at the sample (to round-off) takes everything
    const scalar coincident = 1e-12*max(dMax, VSMALL);
    forAll(donors, i)
    {
        if (mag(donors[i] - sample) <= coincident)
        {
            w = Zero;
            w[i] = 1;
            return;
        }
    }
    scalar sum = 0;
    forAll(donors, i)
    {
        w[i] = 1/mag(donors[i] - sample);
        sum += w[i];
    }
    forAll(w, i)
    {
        w[i] /= sum;
    }
}


template<int N>
bool Foam::leastSquaresDonorWeights::solve
(
    const point& sample,
    const UList<point>& donors,
    const scalar h,
    const label dirs[3],
    scalarList& w
) const
{
    typedef Eigen::Matrix<double, N, 1> rowVector;
    typedef Eigen::Matrix<double, N, N> matrix;

    const label n = donors.size();
    List<rowVector> a(n);
    scalarList omega(n);
    matrix M = matrix::Zero();
    for (label i = 0; i < n; ++i)
    {
        const vector dx = (donors[i] - sample)/h;
        a[i](0) = 1;
        for (label k = 0; k < N - 1; ++k)
        {
            a[i](1 + k) = dx[dirs[k]];
        }
        omega[i] = 1/(magSqr(dx) + 0.01);
        M += omega[i]*a[i]*a[i].transpose();
    }

    const Eigen::SelfAdjointEigenSolver<matrix> eig(M);
    const rowVector lambda = eig.eigenvalues();
    if (lambda(0) <= 0 || lambda(N - 1) > maxCondition_*lambda(0))
    {
        inverseDistance(sample, donors, w);
        return false;
    }

    // w_i = omega_i a_i . (M^-1 e_0)
    const rowVector c =
        eig.eigenvectors()
       *(eig.eigenvectors().row(0).transpose().cwiseQuotient(lambda));
    w.setSize(n);
    for (label i = 0; i < n; ++i)
    {
        w[i] = omega[i]*a[i].dot(c);
        if (mag(w[i]) > maxWeight_)
        {
            inverseDistance(sample, donors, w);
            return false;
        }
    }
    return true;
}


bool Foam::leastSquaresDonorWeights::weights
(
    const point& sample,
    const UList<point>& donors,
    scalarList& w
) const
{
    label dirs[3];
    label nDir = 0;
    for (label d = 0; d < 3; ++d)
    {
        if (active_[d])
        {
            dirs[nDir++] = d;
        }
    }
    const label nUnknown = 1 + nDir;
    const label n = donors.size();

    if (n < nUnknown)
    {
        inverseDistance(sample, donors, w);
        return false;
    }

    scalar h = 0;
    forAll(donors, i)
    {
        h = max(h, mag(donors[i] - sample));
    }
    if (h < VSMALL)
    {
        inverseDistance(sample, donors, w);
        return false;
    }

    // Rows a_i = [1, dx_i/h] and weights omega_i, in units of h (a
    // scale-free condition number); M = sum omega_i a_i a_i^T
    if (nDir == 3)
    {
        return solve<4>(sample, donors, h, dirs, w);
    }
    if (nDir == 2)
    {
        return solve<3>(sample, donors, h, dirs, w);
    }
    inverseDistance(sample, donors, w);
    return false;
}


// ************************************************************************* //
