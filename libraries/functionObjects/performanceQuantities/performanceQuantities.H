/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Namespace
    Foam::performanceQuantities

Description
    The quantities of swimmingPerformance (doc/metrics.md) and the two
    tables it writes, each defined here once: the order of a quantity in
    its enumeration is its place in the rows, and its column (name, unit,
    description) is listed in the same order.

      - swimmingPerformance.dat, one row per time step: time, the signals,
        the coefficients of thrust, drag and net force at the instantaneous
        speed;
      - cycles.dat, one row per completed period [k T, (k + 1) T]: k, its
        bounds, the cycle means of the signals up to the monitor point's
        position (whose mean says nothing) and the cycle quantities.

SourceFiles
    performanceQuantities.C

\*---------------------------------------------------------------------------*/

#ifndef performanceQuantities_H
#define performanceQuantities_H

#include "cycleAverager.H"
#include "outputColumns.H"
#include "FixedList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace performanceQuantities
{

//- The signals of every time step, averaged over the cycles
enum signal
{
    position, speed, acceleration,
    pressureForce, viscousForce, netForce, thrust, drag, lateralForce,
    finPressureForce, finViscousForce, finThrust, finDrag,
    bodyPressureForce, bodyViscousForce, bodyThrust, bodyDrag,
    inputPower, outputPower, lateralPower,
    monitorLateral,
    nSignals
};

//- The coefficients of thrust, drag and net force
enum coefficient
{
    thrustCoeff, dragCoeff, netForceCoeff,
    nCoefficients
};

//- The quantities derived from the means of a cycle
enum cycleQuantity
{
    speedMin, speedMax, speedResidual, excursion,
    finEfficiency, froudeEfficiency, quasiPropulsiveEfficiency,
    strouhal, reynolds, swimmingNumber, slip, strideLength,
    bodyLengthsPerSecond, bodyLengthsPerCycle,
    cycleThrustCoeff, cycleDragCoeff, cycleNetForceCoeff,
    steady,
    nCycleQuantities
};

typedef FixedList<scalar, nSignals> signals;
typedef FixedList<scalar, nCoefficients> coefficientValues;
typedef FixedList<scalar, nCycleQuantities> cycleQuantities;


//- The columns of swimmingPerformance.dat
outputColumns stepColumns();

//- The columns of cycles.dat
outputColumns cycleColumns();

//- The values of a row of swimmingPerformance.dat after its time, and the
//  end of the line
void writeStepValues
(
    Ostream& os,
    const signals& s,
    const coefficientValues& C
);

//- A row of cycles.dat: the cycle c over its nominal bounds [start, end]
//  with its quantities q
void writeCycleRow
(
    Ostream& os,
    const cycleAverager::cycle& c,
    const scalar start,
    const scalar end,
    const cycleQuantities& q
);

} // End namespace performanceQuantities
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
