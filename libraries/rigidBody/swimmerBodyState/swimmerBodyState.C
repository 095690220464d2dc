/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "swimmerBodyState.H"
#include "IOdictionary.H"
#include "Time.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::word Foam::swimmerBodyState::stateName("swimmerBodyState");


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::swimmerBodyState::swimmerBodyState
(
    const objectRegistry& mesh,
    bodyMotion& body
)
:
    regIOobject
    (
        IOobject
        (
            stateName,
            mesh.time().timeName(),
            "uniform",
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        )
    ),
    body_(body)
{
    // Read through a separate IOdictionary: the file handler finds the
    // file in any format, compressed or not, decomposed or collated
    const Time& runTime = mesh.time();
    IOobject io
    (
        stateName,
        runTime.timeName(),
        "uniform",
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (io.typeHeaderOk<IOdictionary>(true))
    {
        const IOdictionary dict(io);
        body_.readState(dict, runTime.value());
        Info<< "swimmerBodyState: body state read from " << io.objectPath()
            << endl;
    }
    else if (runTime.value() != 0)
    {
        FatalErrorInFunction
            << "Restart at time " << runTime.timeName() << " needs the body"
            << " state " << io.objectPath() << ", which is missing or"
            << " unreadable. It is written with every time directory; restart"
            << " from a time that has it (a fresh start is only at time 0)."
            << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::word& Foam::swimmerBodyState::type() const
{
    return IOdictionary::typeName;
}


bool Foam::swimmerBodyState::writeData(Ostream& os) const
{
    body_.writeState(os);
    return os.good();
}


// ************************************************************************* //
