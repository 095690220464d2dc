/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "interfaceQuasiNewton.H"
#include "kinematicsInput.H"
#include "scalarList.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::scalar Foam::interfaceQuasiNewton::defaultInitialRelaxation = 0.1;
const Foam::scalar Foam::interfaceQuasiNewton::defaultFilter = 1e-2;
const Foam::label Foam::interfaceQuasiNewton::maxReuse = 100;


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

Foam::List<Foam::scalarList> toList
(
    const std::vector<Foam::interfaceQuasiNewton::vectorType>& columns
)
{
    Foam::List<Foam::scalarList> list(columns.size());
    forAll(list, i)
    {
        const Foam::interfaceQuasiNewton::vectorType& c = columns[i];
        list[i] = Foam::scalarList(c.data(), c.data() + c.size());
    }
    return list;
}


std::vector<Foam::interfaceQuasiNewton::vectorType> fromList
(
    const Foam::List<Foam::scalarList>& list
)
{
    std::vector<Foam::interfaceQuasiNewton::vectorType> columns;
    for (const Foam::scalarList& c : list)
    {
        columns.push_back
        (
            Eigen::Map<const Foam::interfaceQuasiNewton::vectorType>
            (
                c.cdata(), c.size()
            )
        );
    }
    return columns;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::interfaceQuasiNewton::interfaceQuasiNewton(const checkedDict& couplingDict)
:
    initialRelaxation_
    (
        kinematicsInput::readOrDefault
        (
            couplingDict, "initialRelaxation", defaultInitialRelaxation,
            {0, 1, true, false}
        )
    ),
    filter_
    (
        kinematicsInput::readOrDefault
        (
            couplingDict, "filter", defaultFilter, {0, 1, false, true}
        )
    ),
    reuse_
    (
        couplingDict.found("reuse")
      ? kinematicsInput::readCount(couplingDict, "reuse", 0, maxReuse)
      : 0
    ),
    iterations_(0),
    columns_(0)
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

std::deque<Foam::interfaceQuasiNewton::secantPairs>
Foam::interfaceQuasiNewton::kept() const
{
    std::deque<secantPairs> steps(history_);
    if (!current_.dr.empty())
    {
        steps.push_front(current_);
    }
    while (label(steps.size()) > reuse_)
    {
        steps.pop_back();
    }
    return steps;
}


Foam::interfaceQuasiNewton::vectorType Foam::interfaceQuasiNewton::update
(
    const vectorType& x,
    const vectorType& r
)
{
    const Eigen::Index n = r.size();

    // The columns newest first: the current step's, then the kept steps'
    std::vector<const vectorType*> dr, dxTilde;
    auto add = [&](const secantPairs& pairs)
    {
        for (std::size_t i = pairs.dr.size(); i-- > 0; )
        {
            dr.push_back(&pairs.dr[i]);
            dxTilde.push_back(&pairs.dxTilde[i]);
        }
    };
    add(current_);
    for (const secantPairs& step : history_)
    {
        add(step);
    }

    // Filter (modified Gram-Schmidt, newest first): at most n columns, each
    // with an orthogonal part above filter_ times its norm
    Eigen::MatrixXd basis(n, 0);
    std::vector<std::size_t> used;
    for (std::size_t j = 0; j < dr.size() && Eigen::Index(used.size()) < n; ++j)
    {
        const scalar norm = dr[j]->norm();
        vectorType q(*dr[j]);
        for (Eigen::Index i = 0; i < basis.cols(); ++i)
        {
            q -= basis.col(i).dot(q)*basis.col(i);
        }
        const scalar orthogonal = q.norm();
        if (norm > 0 && orthogonal > filter_*norm)
        {
            basis.conservativeResize(n, basis.cols() + 1);
            basis.col(basis.cols() - 1) = q/orthogonal;
            used.push_back(j);
        }
    }
    columns_ = used.size();

    if (used.empty())
    {
        return x + initialRelaxation_*r;
    }

    Eigen::MatrixXd V(n, used.size()), W(n, used.size());
    for (std::size_t j = 0; j < used.size(); ++j)
    {
        V.col(j) = *dr[used[j]];
        W.col(j) = *dxTilde[used[j]];
    }
    const vectorType c = V.householderQr().solve(-r);

    return x + r + W*c;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::interfaceQuasiNewton::newStep()
{
    history_ = kept();
    current_ = secantPairs();
    iterations_ = 0;
    columns_ = 0;
}


Foam::interfaceQuasiNewton::vectorType Foam::interfaceQuasiNewton::next
(
    const vectorType& x,
    const vectorType& xTilde
)
{
    if (x.size() != xTilde.size() || (iterations_ > 0 && x.size() != rLast_.size()))
    {
        FatalErrorInFunction
            << "Guess of size " << label(x.size()) << " and load of size "
            << label(xTilde.size()) << " (last residual: "
            << label(rLast_.size()) << ')' << exit(FatalError);
    }

    const vectorType r = xTilde - x;
    if (iterations_ > 0)
    {
        current_.dr.push_back(r - rLast_);
        current_.dxTilde.push_back(xTilde - xTildeLast_);
    }
    rLast_ = r;
    xTildeLast_ = xTilde;
    ++iterations_;

    return update(x, r);
}


void Foam::interfaceQuasiNewton::write(Ostream& os) const
{
    if (reuse_ == 0)
    {
        return;
    }
    const std::deque<secantPairs> steps(kept());
    os.beginBlock("secantPairs");
    for (std::size_t i = 0; i < steps.size(); ++i)
    {
        os.beginBlock(word("step" + std::to_string(i)));
        os.writeEntry("dr", toList(steps[i].dr));
        os.writeEntry("dxTilde", toList(steps[i].dxTilde));
        os.endBlock();
    }
    os.endBlock();
}


void Foam::interfaceQuasiNewton::read(const dictionary& dict)
{
    history_.clear();
    current_ = secantPairs();
    iterations_ = 0;
    columns_ = 0;

    const dictionary* pairs = dict.findDict("secantPairs");
    if (reuse_ == 0 || !pairs)
    {
        return;
    }
    for (label i = 0; i < reuse_; ++i)
    {
        const dictionary* step = pairs->findDict(word("step" + std::to_string(i)));
        if (!step)
        {
            break;
        }
        secantPairs s;
        s.dr = fromList(step->get<List<scalarList>>("dr"));
        s.dxTilde = fromList(step->get<List<scalarList>>("dxTilde"));
        if (s.dr.size() != s.dxTilde.size())
        {
            FatalIOErrorInFunction(*step)
                << "Entries 'dr' and 'dxTilde' of " << step->name()
                << " have " << label(s.dr.size()) << " and "
                << label(s.dxTilde.size()) << " columns" << exit(FatalIOError);
        }
        history_.push_back(s);
    }
}


// ************************************************************************* //
