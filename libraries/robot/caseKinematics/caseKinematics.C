/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "caseKinematics.H"
#include "Time.H"
#include "IFstream.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::dictionary Foam::caseKinematics(const Time& runTime)
{
    const fileName file = runTime.path()/runTime.constant()/"dynamicMeshDict";
    if (!isFile(file))
    {
        FatalErrorInFunction
            << "Cannot find " << file << ": the fin kinematics are read from"
            << " its swimmerMotionCoeffs/kinematics" << exit(FatalError);
    }
    IFstream is(file);
    const dictionary meshDict(is);
    const dictionary* coeffs = meshDict.findDict("swimmerMotionCoeffs");
    const dictionary* kin = coeffs ? coeffs->findDict("kinematics") : nullptr;
    if (!kin)
    {
        FatalIOErrorInFunction(meshDict)
            << "No swimmerMotionCoeffs/kinematics in " << file
            << exit(FatalIOError);
    }
    return *kin;
}


// ************************************************************************* //
