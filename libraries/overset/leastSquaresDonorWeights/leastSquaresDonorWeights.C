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

    // Rows [1, dx/h] and weights omega, in units of h (scale-free condition)
    Eigen::MatrixXd A(n, nUnknown);
    Eigen::VectorXd omega(n);
    for (label i = 0; i < n; ++i)
    {
        const vector dx = (donors[i] - sample)/h;
        A(i, 0) = 1;
        for (label k = 0; k < nDir; ++k)
        {
            A(i, 1 + k) = dx[dirs[k]];
        }
        omega(i) = 1/(magSqr(dx) + 0.01);
    }
    const Eigen::MatrixXd M = A.transpose()*omega.asDiagonal()*A;

    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(M);
    const Eigen::VectorXd lambda = eig.eigenvalues();
    if (lambda(0) <= 0 || lambda(nUnknown - 1) > maxCondition_*lambda(0))
    {
        inverseDistance(sample, donors, w);
        return false;
    }

    // w_i = omega_i A_i . (M^-1 e_0)
    const Eigen::VectorXd c =
        eig.eigenvectors()
       *(eig.eigenvectors().row(0).transpose().cwiseQuotient(lambda));
    w.setSize(n);
    for (label i = 0; i < n; ++i)
    {
        w[i] = omega(i)*A.row(i).dot(c);
        if (mag(w[i]) > maxWeight_)
        {
            inverseDistance(sample, donors, w);
            return false;
        }
    }
    return true;
}


// ************************************************************************* //
