// Issue 6: the reduced substructure, the objectives and identification on noise-free
// synthetic records made by the complete structural model.
#include <gtest/gtest.h>

#include <chrono>
#include <iostream>
#include <numbers>

#include "core/analysis/newmark.h"
#include "core/analysis/substructure.h"
#include "core/dsp/fft.h"
#include "core/util/error.h"
#include "ident_fixture.h"
#include "support/expect_close.h"

using namespace spud;
using namespace spud::ident;
using spud::test::lab;


TEST(ReducedSubstructure, EqualsTheFullSubstructureTransfer) {
  const auto& c = lab();
  const Substructure full = Substructure::onLeg(c.model, c.s, 0, 0.0, 0.428);
  const ReducedSubstructure all(c.model, 0, 0.428, c.internal, -1), kept(c.model, 0, 0.428, c.internal, 12);
  Eigen::VectorXd w(4);
  w << 2 * M_PI * 200, 2 * M_PI * 350, 2 * M_PI * 500, 2 * M_PI * 516;
  std::vector<Eigen::MatrixXcd> Ta, Tk;
  all.transfer(c.truth, w, Ta);
  kept.transfer(c.truth, w, Tk);
  // The full substructure's interface columns are in its own DOF order; compare through
  // the interface node's u, v, theta selectors.
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    const Eigen::MatrixXcd Tf = substructureTransfer(c.model, full, c.internal, w[k]);
    Eigen::MatrixXcd TfOrdered(Tf.rows(), 3);
    const int node = c.model.nodeAt(Location::onLeg(0, 0.428));
    for (int comp = 0; comp < 3; ++comp) {
      const int dof = c.model.nodes()[node].dof[comp][0].dof;
      const auto it = std::find(full.interfaceDofs().begin(), full.interfaceDofs().end(), dof);
      TfOrdered.col(comp) = Tf.col(it - full.interfaceDofs().begin());
    }
    // All modes: equal up to the eigenvectors' rounding (stiffness spread ~1e10).
    EXPECT_LT((Ta[k] - TfOrdered).norm(), 1e-5 * TfOrdered.norm()) << w[k];
    if (w[k] <= 2 * M_PI * 500) {
      EXPECT_LT((Tk[k] - TfOrdered).norm(), 1e-3 * TfOrdered.norm()) << w[k];
    }
  }
  // Changing kr changes only the pivot term: compare a second kr against a rebuilt model.
  RigSpec rig = c.session.rig;
  rig.legs[0].support.kr = 900.0;
  const FrameModel m2 = buildFrameModel(rig, c.stations);
  const ReducedSubstructure r2(m2, 0, 0.428, c.internal, -1);
  SubstructureParameters p = c.truth;
  p.supportKr = 900.0;
  EXPECT_TRUE(test::relClose(all.frequenciesHz(p)[0], r2.frequenciesHz(p)[0], 1e-9));
}

TEST(ReducedSubstructure, PoleResidueFormEqualsTheModalSum) {
  // The fast path (static shapes + one real residue per mode, lines in chunks of 256)
  // against the straightforward stiffness-and-mass modal sum, over 0-1000 Hz on 700 lines
  // (three chunks), for parameters across the search bounds.
  const auto& c = lab();
  const ReducedSubstructure kept(c.model, 0, 0.428, c.internal, 12), all(c.model, 0, 0.428, c.internal, -1);
  const Eigen::VectorXd w = Eigen::VectorXd::LinSpaced(700, 2 * M_PI * 1.0, 2 * M_PI * 1000.0);
  for (const ReducedSubstructure* r : {&kept, &all})
    for (const SubstructureParameters& p : {SubstructureParameters{300.0, 0.0, 0.0}, SubstructureParameters{600.0, 0.5, 2e-6},
                                             SubstructureParameters{1100.0, 20.0, 2e-5}}) {
      std::vector<Eigen::MatrixXcd> T;
      r->transfer(p, w, T);
      Eigen::MatrixXd re, im;
      transferOnLines(r->poleResidue(p), w, re, im);
      ASSERT_EQ(re.cols(), r->outputCount() * 3);
      ASSERT_EQ(re.rows(), w.size());
      double worst = 0.0;
      for (Eigen::Index k = 0; k < w.size(); ++k)
        for (Eigen::Index j = 0; j < r->outputCount(); ++j)
          for (int cc = 0; cc < 3; ++cc) {
            const std::complex<double> fast(re(k, j * 3 + cc), im(k, j * 3 + cc));
            worst = std::max(worst, std::abs(fast - T[static_cast<size_t>(k)](j, cc)) / T[static_cast<size_t>(k)].norm());
          }
      EXPECT_LT(worst, 1e-9) << "kr " << p.supportKr << ", basis " << r->basisSize();
    }
}

TEST(ReducedSubstructure, SecularModesEqualTheDenseGeneralisedSolver) {
  // modes() (rank-one update of the kr = 0 modes) against Eigen's generalised solver on
  // K_red(kr), M_red, across and beyond the search bounds; the shapes compared as
  // sign-free projectors phi_q phi_q^T.
  const auto& c = lab();
  for (int kept : {12, -1}) {
    const ReducedSubstructure r(c.model, 0, 0.428, c.internal, kept);
    for (double kr : {1.0, 275.0, 550.0, 1100.0, 1e6}) {
      const auto fast = r.modes(kr), ref = r.modesByDenseSolver(kr);
      ASSERT_EQ(fast.lambda.size(), ref.lambda.size());
      const Eigen::Index n = ref.lambda.size();
      // Both solvers are backward stable: errors of rounding times the largest eigenvalue
      // (the static shapes' ~1e13 here, so ~1e-3 absolute). The modes the objectives divide
      // exactly (the lowest few) then agree to 1e-9 of themselves (measured: <= 3e-10).
      for (Eigen::Index q = 0; q < std::min<Eigen::Index>(4, n); ++q)
        EXPECT_NEAR(fast.lambda[q], ref.lambda[q], 1e-9 * ref.lambda[q]) << "kr " << kr << " mode " << q;
      EXPECT_LT((fast.lambda - ref.lambda).cwiseAbs().maxCoeff(), 1e-12 * ref.lambda.maxCoeff());
      for (Eigen::Index q = 0; q < std::min<Eigen::Index>(12, n); ++q) {
        const Eigen::MatrixXd pf = fast.phi.col(q) * fast.phi.col(q).transpose(), pr = ref.phi.col(q) * ref.phi.col(q).transpose();
        EXPECT_LT((pf - pr).norm(), 1e-8 * pr.norm()) << "kr " << kr << " mode " << q << " basis " << n;
      }
    }
  }
}

TEST(ReducedSubstructure, HighModeSeriesEqualsTheModalSumOnBothDomainsGrids) {
  // The modes far above the lines enter as one power series (transferSplit): on the
  // frequency domain's band (200-500 Hz) and the time domain's grid (to 1000 Hz) it must
  // be in use and agree with the straightforward modal sum to rounding, at the bounds'
  // extremes of damping where the series converges slowest.
  const auto& c = lab();
  const ReducedSubstructure kept(c.model, 0, 0.428, c.internal, 12), all(c.model, 0, 0.428, c.internal, -1);
  const Eigen::VectorXd band = Eigen::VectorXd::LinSpaced(2458, 2 * M_PI * 200.0, 2 * M_PI * 500.0);
  const Eigen::VectorXd timeGrid = Eigen::VectorXd::LinSpaced(4096, 2 * M_PI * 1000.0 / 4096, 2 * M_PI * 1000.0);
  for (const ReducedSubstructure* r : {&kept, &all})
    for (const Eigen::VectorXd* w : {&band, &timeGrid})
      for (const SubstructureParameters& p : {SubstructureParameters{275.0, 0.0, 0.0}, SubstructureParameters{1100.0, 20.0, 2e-5}}) {
        const PoleResidueTransfer pr = r->poleResidue(p);
        const TransferSplit split = transferSplit(pr, w->maxCoeff());
        EXPECT_GT(split.seriesTerms, 0);
        EXPECT_LT(split.exactModes, pr.lambda.size() / 2) << "most modes lie far above the grid";
        std::vector<Eigen::MatrixXcd> T;
        r->transfer(p, *w, T);
        Eigen::MatrixXd re, im;
        transferOnLines(pr, *w, re, im);
        double worst = 0.0;
        for (Eigen::Index k = 0; k < w->size(); ++k)
          for (Eigen::Index j = 0; j < r->outputCount(); ++j)
            for (int cc = 0; cc < 3; ++cc) {
              const std::complex<double> fast(re(k, j * 3 + cc), im(k, j * 3 + cc));
              worst = std::max(worst, std::abs(fast - T[static_cast<size_t>(k)](j, cc)) / T[static_cast<size_t>(k)].norm());
            }
        std::cout << "[transfer] basis " << r->basisSize() << ", to " << w->maxCoeff() / (2 * M_PI) << " Hz, kr " << p.supportKr
                  << ": " << split.exactModes << " of " << pr.lambda.size() << " modes exact, " << split.seriesTerms
                  << " series terms, worst relative difference " << worst << "\n";
        EXPECT_LT(worst, 1e-10) << "kr " << p.supportKr << ", basis " << r->basisSize() << ", exact modes " << split.exactModes
                                << ", terms " << split.seriesTerms;
      }
}

TEST(Objectives, NoiseFreeRecordsFitExactlyAtTheTruth) {
  const auto& c = lab();
  const ReducedSubstructure model(c.model, 0, 0.428, c.internal);
  const SubstructureRecord rec = c.record(3);
  ObjectiveOptions o;
  o.skipSeconds = 0.6;  // > 5 decay time constants (0.09 s) of the 516 Hz mode
  const TimeDomainObjective t(model, rec, o);
  const Eigen::VectorXd r = t.residuals(c.truth);
  const double relRms = std::sqrt(r.squaredNorm() / static_cast<double>(r.size()));
  std::cout << "[objectives] time-domain residual RMS at the truth, relative to the signal: " << relRms << "\n";
  EXPECT_LT(relRms, 2e-3);
  SubstructureParameters off = c.truth;
  off.supportKr *= 1.05;
  EXPECT_GT(t.fitness(c.truth), 1.5 * t.fitness(off));
  const FrequencyDomainObjective f(model, rec, o);
  EXPECT_GT(f.fitness(c.truth), f.fitness(off));
}

TEST(Objectives, PlainNewmarkAtTheDataStepIsBiasedTheExactModelIsNot) {
  // Trap (1) of issue 6: at 0.5 ms, Newmark lowers the ~500 Hz mode by ~16-20%, so its
  // in-band response differs strongly from the exact band-limited model.
  const auto& c = lab();
  const SubstructureRecord rec = c.record(5);
  const Substructure full = Substructure::onLeg(c.model, c.s, 0, 0.0, 0.428);
  Eigen::MatrixXd aj(full.nj(), rec.interface.cols());
  const int node = c.model.nodeAt(Location::onLeg(0, 0.428));
  for (int comp = 0; comp < 3; ++comp) {
    const int dof = c.model.nodes()[node].dof[comp][0].dof;
    const auto it = std::find(full.interfaceDofs().begin(), full.interfaceDofs().end(), dof);
    aj.row(it - full.interfaceDofs().begin()) = rec.interface.row(comp);
  }
  const Eigen::MatrixXd y = evaluateOutputs(c.model, full, c.internal, runSubstructure(full, aj, 1.0 / rec.sampleRate));
  // Compare in band, after the start transient.
  auto bandRms = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXcd X = dsp::rfft(x.segment(800, 3200));
    for (Eigen::Index k = 0; k < X.size(); ++k) {
      const double f = k * rec.sampleRate / 3200.0;
      if (f < 200 || f > 500) X[k] = 0;
    }
    return dsp::irfft(X, 3200);
  };
  const Eigen::VectorXd exact = bandRms(rec.internal.row(1).transpose()), newmark = bandRms(y.row(1).transpose());
  const double err = (newmark - exact).norm() / exact.norm();
  std::cout << "[objectives] plain Newmark at 0.5 ms vs exact, in-band RMS difference: " << err << "\n";
  EXPECT_GT(err, 0.1);
}

TEST(Identification, NoiseFreeRecordRecoversSupportKrInBothDomains) {
  const auto& c = lab();
  const ReducedSubstructure model(c.model, 0, 0.428, c.internal);
  const SubstructureRecord rec = c.record(7);
  const std::vector<Unknown> unk = {{"support_kr", 275.0, 1100.0}, {"alpha", 0.0, 20.0}, {"beta", 0.0, 2e-5}};
  IdentifyOptions o;
  // The unknown initial state decays like exp(-t / 0.093 s): after 1 s it is 2e-5 of the
  // response, below what a 0.5% test can see (after 0.6 s it is still 0.16%).
  o.objective.skipSeconds = 1.0;
  o.ga.runs = 6;  // a reduced budget for the test (the study: 15 x 100 generations)
  o.ga.generations = 40;
  o.ga.seed = 11;
  for (Domain d : {Domain::Time, Domain::Frequency}) {
    o.domain = d;
    const auto t0 = std::chrono::steady_clock::now();
    const RecordIdentification r = identifyRecord(model, rec, c.truth, unk, o);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double err = std::abs(r.parameters.supportKr - c.truth.supportKr) / c.truth.supportKr;
    std::cout << "[identify] " << (d == Domain::Time ? "time" : "frequency") << ": support_kr " << r.parameters.supportKr
              << " (truth " << c.truth.supportKr << ", error " << 100 * err << "%), alpha " << r.parameters.alpha << ", beta "
              << r.parameters.beta << ", " << r.evaluations << " evaluations in " << secs << " s, SE(kr) "
              << r.stdErrors.at("support_kr") << "\n";
    EXPECT_LT(err, 0.005);
  }
}

TEST(Identification, TimeDomainStandardErrorsAreTheScatterOverRecords) {
  // The standard error a fit reports is the spread of its answer over records that differ
  // only in their noise. Sixteen records of one rig, each with its own force and 5% white
  // noise on every channel (declared, so the fit whitens by it); the scatter of support_kr
  // over them against the RMS of the fits' own standard errors. With the band's correlation
  // counted twice (before 2026-12-22) the standard errors read 1.8 times the scatter.
  const auto& c = lab();
  const ReducedSubstructure model(c.model, 0, 0.428, c.internal);
  const std::vector<Unknown> unk = {{"support_kr", 275.0, 1100.0}, {"alpha", 0.0, 20.0}, {"beta", 0.0, 2e-5}};
  IdentifyOptions o;
  o.domain = Domain::Time;
  o.objective.skipSeconds = 0.6;  // the unknown initial state has decayed to 0.16% (exp(-t / 0.093 s))
  o.ga.runs = 2;  // the polish finds the optimum from a rough global search
  o.ga.generations = 20;
  std::mt19937_64 rng(17);
  std::vector<double> kr, se;
  for (std::uint64_t seed = 101; seed <= 116; ++seed) {
    o.ga.seed = seed;
    const RecordIdentification r = identifyRecord(model, test::withDeclaredNoise(c.record(seed), 5.0, 5.0, rng), c.truth, unk, o);
    kr.push_back(r.parameters.supportKr);
    se.push_back(r.stdErrors.at("support_kr"));
  }
  const Eigen::Map<const Eigen::VectorXd> k(kr.data(), static_cast<Eigen::Index>(kr.size())), e(se.data(), k.size());
  const double scatter = std::sqrt((k.array() - k.mean()).square().sum() / static_cast<double>(k.size() - 1));
  const double rmsSe = std::sqrt(e.squaredNorm() / static_cast<double>(e.size()));
  std::cout << "[standard errors] support_kr over 16 records: mean " << k.mean() << " (truth " << c.truth.supportKr << "), scatter "
            << scatter << ", RMS standard error " << rmsSe << "\n";
  // Sixteen records pin the scatter to about +-18% (one sigma).
  EXPECT_GT(scatter / rmsSe, 0.7);
  EXPECT_LT(scatter / rmsSe, 1.4);
}

TEST(Identification, BadInputIsRefusedBeforeAnyComputation) {
  const auto& c = lab();
  const ReducedSubstructure model(c.model, 0, 0.428, c.internal);
  SubstructureRecord rec = c.record(1);
  IdentifyOptions o;
  EXPECT_THROW(identifyRecord(model, rec, c.truth, {{"support_kr", 500.0, 400.0}}, o), InputError);
  EXPECT_THROW(identifyRecord(model, rec, c.truth, {{"fixity", 1.0, 2.0}}, o), InputError);
  o.objective.bandHighHz = 1500.0;
  EXPECT_THROW(identifyRecord(model, rec, c.truth, {{"support_kr", 275.0, 1100.0}}, o), InputError);
  o.objective.bandHighHz = 500.0;
  o.objective.samples = 8192;
  EXPECT_THROW(identifyRecord(model, rec, c.truth, {{"support_kr", 275.0, 1100.0}}, o), InputError);
}
