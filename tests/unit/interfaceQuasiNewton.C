/*---------------------------------------------------------------------------*\
  swimFoam: bio-inspired swimmer simulation on OpenFOAM
  Copyright (C) 2026 swimFoam developers
  License: GPL-3.0-or-later (see LICENSE)

Description
    interfaceQuasiNewton (IQN-ILS): on the linear fixed point x = b - M x
    (M symmetric positive, eigenvalues 0.01 to 20: plain iteration
    diverges) the n-dimensional guess is (M + I)^-1 b to round-off after
    n + 1 evaluations; a smooth nonlinear map converges superlinearly to
    its Newton solution; the first step is the relaxed one; reused pairs
    solve the next step of a linear map at its first evaluation, and
    survive the write/read round trip exactly; a sixDoF body under an
    added-mass force, iterated by it, reaches the monolithic acceleration
    F/(m + m_added) per direction where the fixed relaxation does not; bad
    input.
\*---------------------------------------------------------------------------*/

#include <catch2/catch.hpp>
#include "testSupport.H"
#include "interfaceQuasiNewton.H"
#include "sixDoFBody.H"

using namespace Foam;

namespace
{

typedef interfaceQuasiNewton::vectorType vectorType;

const label n = 6;

//- Symmetric positive M = Q diag(lambda) Q^T, lambda from 0.01 to 20
//  (geometric), Q orthogonal from the QR of a fixed matrix
Eigen::MatrixXd spreadMatrix()
{
    Eigen::MatrixXd A(n, n);
    for (label i = 0; i < n; ++i)
    {
        for (label j = 0; j < n; ++j)
        {
            A(i, j) = std::sin(1.0 + 3*i + 7*j*j) + (i == j ? 0.5 : 0);
        }
    }
    const Eigen::MatrixXd Q = A.householderQr().householderQ();
    Eigen::VectorXd lambda(n);
    for (label i = 0; i < n; ++i)
    {
        lambda(i) = 0.01*std::pow(2000.0, scalar(i)/(n - 1));
    }
    return Q*lambda.asDiagonal()*Q.transpose();
}

vectorType rhs()
{
    vectorType b(n);
    b << 1, -2, 0.5, 3, -0.25, 1.5;
    return b;
}

}


TEST_CASE("interfaceQuasiNewton: linear map exact after n + 1 evaluations", "[interfaceQuasiNewton]")
{
    const Eigen::MatrixXd M = spreadMatrix();
    const vectorType b = rhs();
    const vectorType exact =
        (M + Eigen::MatrixXd::Identity(n, n)).partialPivLu().solve(b);
    auto H = [&](const vectorType& x) -> vectorType { return b - M*x; };

    // Plain iteration diverges: the spectral radius of -M is 20
    {
        vectorType x = vectorType::Zero(n);
        for (label k = 0; k < 10; ++k)
        {
            x = H(x);
        }
        CHECK((x - exact).norm() > 1e6*exact.norm());
    }

    // Without the filter: exact after n + 1 evaluations
    interfaceQuasiNewton iqn(swimTest::dict("initialRelaxation 0.05; filter 0;"));
    vectorType x = vectorType::Zero(n);
    for (label k = 0; k <= n; ++k)
    {
        x = iqn.next(x, H(x));
    }
    const scalar err = (x - exact).norm()/exact.norm();
    INFO("relative error after " << iqn.iterations() << " evaluations: " << err);
    CHECK(iqn.iterations() == n + 1);
    CHECK(iqn.columns() == n);
    CHECK(err < 1e-12);
    // ... and its residual vanishes to round-off
    CHECK((H(x) - x).norm() < 1e-11*b.norm());

    // With the default filter (nearly parallel secant steps left out) a few
    // evaluations more
    interfaceQuasiNewton filtered(swimTest::dict("initialRelaxation 0.05;"));
    CHECK(filtered.filter() == interfaceQuasiNewton::defaultFilter);
    x = vectorType::Zero(n);
    while ((x - exact).norm() > 1e-12*exact.norm() && filtered.iterations() < 4*n)
    {
        x = filtered.next(x, H(x));
    }
    INFO("default filter: " << filtered.iterations() << " evaluations");
    CHECK((x - exact).norm() <= 1e-12*exact.norm());
    CHECK(filtered.iterations() <= 2*n);
}


TEST_CASE("interfaceQuasiNewton: nonlinear map converges superlinearly", "[interfaceQuasiNewton]")
{
    const Eigen::MatrixXd M = spreadMatrix();
    const vectorType b = rhs();
    // H(x) = b - M x - 0.2 sin(x) (componentwise): smooth, dH/dx =
    // -M - 0.2 diag(cos x), plain iteration diverges
    auto H = [&](const vectorType& x) -> vectorType
    {
        return b - M*x - 0.2*x.array().sin().matrix();
    };

    // The independent solution: Newton on x - H(x) = 0
    vectorType exact = vectorType::Zero(n);
    for (label k = 0; k < 50; ++k)
    {
        const Eigen::MatrixXd J =
            Eigen::MatrixXd::Identity(n, n) + M
          + (0.2*exact.array().cos()).matrix().asDiagonal().toDenseMatrix();
        exact -= J.partialPivLu().solve(exact - H(exact));
    }
    REQUIRE((exact - H(exact)).norm() < 1e-14*b.norm());

    interfaceQuasiNewton iqn(swimTest::dict("initialRelaxation 0.05;"));
    vectorType x = vectorType::Zero(n);
    std::vector<scalar> errors{(x - exact).norm()};
    while (errors.back() > 1e-13*exact.norm() && iqn.iterations() < 40)
    {
        x = iqn.next(x, H(x));
        errors.push_back((x - exact).norm());
    }
    std::ostringstream history;
    for (const scalar e : errors)
    {
        history << ' ' << e;
    }
    INFO("errors:" << history.str());
    REQUIRE(errors.back() <= 1e-13*exact.norm());
    CHECK(iqn.iterations() <= 3*n);
    // Superlinear: once the secant model spans the space (n + 1
    // evaluations), each step gains more than a factor 20 and the last
    // ones more than 100, where the best fixed relaxation on this spectrum
    // contracts by (21 - 1.01)/(21 + 1.01) = 0.91 per step
    const label k = n + 1;
    REQUIRE(label(errors.size()) > k + 4);
    for (label i = k; i + 1 < label(errors.size()); ++i)
    {
        CHECK(errors[i + 1] < 0.05*errors[i]);
    }
    const label last = errors.size() - 1;
    CHECK(errors[last] < 1e-8*errors[last - 4]);
}


TEST_CASE("interfaceQuasiNewton: the first step is relaxed", "[interfaceQuasiNewton]")
{
    interfaceQuasiNewton iqn(swimTest::dict("initialRelaxation 0.3;"));
    vectorType x(3), xTilde(3);
    x << 1, 2, 3;
    xTilde << 2, 0, 3.5;
    const vectorType next = iqn.next(x, xTilde);
    CHECK(next(0) == 1 + 0.3*1);
    CHECK(next(1) == 2 + 0.3*(-2));
    CHECK(next(2) == 3 + 0.3*0.5);
    CHECK(iqn.columns() == 0);

    // The default relaxation, and a new step without reuse starts over
    interfaceQuasiNewton plain(swimTest::dict(""));
    CHECK(plain.initialRelaxation() == interfaceQuasiNewton::defaultInitialRelaxation);
    plain.next(x, xTilde);
    plain.next(xTilde, x);
    CHECK(plain.columns() == 1);
    plain.newStep();
    CHECK(plain.next(x, xTilde)(1) == 2 + 0.1*(-2));
    CHECK(plain.columns() == 0);
}


TEST_CASE("interfaceQuasiNewton: reused pairs, restart round trip", "[interfaceQuasiNewton][restart]")
{
    const Eigen::MatrixXd M = spreadMatrix();
    const vectorType b = rhs();
    auto H = [&](const vectorType& x, const scalar s) -> vectorType
    {
        return s*b - M*x;
    };

    interfaceQuasiNewton iqn
    (
        swimTest::dict("initialRelaxation 0.05; filter 0; reuse 2;")
    );
    vectorType x = vectorType::Zero(n);
    for (label k = 0; k <= n; ++k)
    {
        x = iqn.next(x, H(x, 1));
    }

    // The next step (another b): the kept pairs describe the same linear
    // map, so the first evaluation gives the exact solution
    OStringStream os(IOstream::ASCII);
    os.precision(std::numeric_limits<scalar>::max_digits10);
    iqn.write(os);
    iqn.newStep();
    const vectorType exact2 =
        (M + Eigen::MatrixXd::Identity(n, n)).partialPivLu().solve(-0.5*b);
    const vectorType x0 = 0.3*x;
    const vectorType next = iqn.next(x0, H(x0, -0.5));
    INFO("state:\n" << os.str().c_str());
    CHECK(iqn.columns() == n);
    CHECK((next - exact2).norm() < 1e-12*exact2.norm());

    // Restarted from the written pairs: the same guess, bit for bit
    interfaceQuasiNewton restarted
    (
        swimTest::dict("initialRelaxation 0.05; filter 0; reuse 2;")
    );
    restarted.read(dictionary(IStringStream(os.str())()));
    const vectorType again = restarted.next(x0, H(x0, -0.5));
    CHECK((again - next).cwiseAbs().maxCoeff() == 0);
}


TEST_CASE("interfaceQuasiNewton: a sixDoF body under added mass reaches the monolithic acceleration", "[interfaceQuasiNewton][sixDoF]")
{
    // Added mass 9.6 m in sway, 0.05 m in surge, 2 I in yaw, 0.3 I about x
    // and y: the fluid force -m_added a for the guessed acceleration a
    const scalar m = 0.0081706;
    const vector I(1e-4, 7e-4, 7e-4);
    const vector F0(-1e-3, 2e-3, 1e-4);
    const vector tau0(1e-5, -2e-5, 3e-5);
    const vector mAdded(0.05*m, 9.6*m, 0);
    const vector iAdded(0.3*I.x(), 0.3*I.y(), 2*I.z());
    const std::string rigid =
        "mass 0.0081706; centreOfMass (0 0 0);"
        " momentOfInertia (1e-4 7e-4 7e-4); solver { type Newmark; }";

    auto solve = [&](const std::string& coupling, const label outer)
    {
        auto b = swimTest::body("body { type sixDoF; " + rigid + " " + coupling + " }");
        const auto& six = refCast<const bodyMotions::sixDoFBody>(b());
        const scalar dt = 1e-3;
        for (label k = 0; k < outer && !(k > 0 && b->converged()); ++k)
        {
            const vector a = six.motion().state().a();
            // tau in the body frame (the body starts aligned: global)
            const vector alpha = cmptDivide(six.motion().state().tau(), I);
            const vector F = F0 - cmptMultiply(mAdded, a);
            const vector M = tau0 - cmptMultiply(iAdded, alpha);
            b->update(dt, dt, F, M, k == 0);
        }
        return b;
    };

    const std::string tol = "tolerance 1e-9; maxIterations 30;";
    auto iqn = solve("coupling { " + tol + " initialRelaxation 0.1; }", 31);
    const auto& motion = refCast<const bodyMotions::sixDoFBody>(iqn()).motion();
    INFO("quasiNewton: " << iqn->couplingIterations() << " iterations, residual "
        << iqn->couplingResidual());
    CHECK(iqn->converged());
    CHECK(iqn->couplingIterations() <= 8);
    const vector aMono(cmptDivide(F0, vector(m, m, m) + mAdded));
    const vector alphaMono(cmptDivide(tau0, I + iAdded));
    CHECK(mag(motion.state().a() - aMono) < 1e-7*mag(aMono));
    CHECK
    (
        mag(cmptDivide(motion.state().tau(), I) - alphaMono)
      < 1e-6*mag(alphaMono)
    );

    // The fixed relaxation that the sway needs (0.1 < 2/(1 + 9.6)) leaves
    // the surge converging by 0.9 per iteration: not within 30
    auto relaxed = solve
    (
        "accelerationRelaxation 0.1; coupling { " + tol + " method relaxation; }",
        31
    );
    INFO("relaxation: residual " << relaxed->couplingResidual());
    CHECK(!relaxed->converged());
    CHECK(relaxed->couplingIterations() == 30);
}


TEST_CASE("interfaceQuasiNewton: bad input names the keyword", "[interfaceQuasiNewton]")
{
    auto message = [](const std::string& text)
    {
        return swimTest::fatalMessage
        (
            [&]{ interfaceQuasiNewton q(swimTest::dict(text)); }
        );
    };
    CHECK_THAT(message("initialRelaxation 0;"), Catch::Contains("'initialRelaxation'"));
    CHECK_THAT(message("initialRelaxation 1.5;"), Catch::Contains("(0, 1]"));
    CHECK_THAT(message("reuse -1;"), Catch::Contains("'reuse'"));
    CHECK_THAT(message("reuse 101;"), Catch::Contains("'reuse'"));
    CHECK_THAT(message("filter 1;"), Catch::Contains("'filter'"));
    CHECK_THAT(message("filter -1e-3;"), Catch::Contains("[0, 1)"));
    CHECK(message("initialRelaxation 1; filter 0; reuse 100;").empty());

    const std::string body =
        "body { type sixDoF; mass 1; centreOfMass (0 0 0);"
        " momentOfInertia (1 1 1); solver { type Newmark; }"
        " coupling { tolerance 1e-6; maxIterations 5; method newton; } }";
    const std::string sixDoF = swimTest::fatalMessage([&]{ swimTest::body(body); });
    CHECK_THAT(sixDoF, Catch::Contains("'method'"));
    CHECK_THAT(sixDoF, Catch::Contains("quasiNewton"));
}


// ************************************************************************* //
