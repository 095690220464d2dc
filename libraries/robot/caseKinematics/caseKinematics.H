/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Function
    Foam::caseKinematics

Description
    The fin kinematics a robot is designed for: the dictionary
    swimmerMotionCoeffs/kinematics of the case's constant/dynamicMeshDict,
    the one the flow solver's swimmerMotion reads, so the robot utilities
    (swimMechanism, swimMotorTorque) and the simulation share one source.
    A missing file or sub-dictionary stops with the file's name and what is
    missing.

Usage
    \verbatim
    swimmerMotionCoeffs             // constant/dynamicMeshDict
    {
        kinematics
        {
            type        cownoseRay;
            ...
        }
    }
    \endverbatim

SourceFiles
    caseKinematics.C

\*---------------------------------------------------------------------------*/

#ifndef caseKinematics_H
#define caseKinematics_H

#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class Time;

//- The case's swimmerMotionCoeffs/kinematics (constant/dynamicMeshDict)
dictionary caseKinematics(const Time& runTime);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
