// RAII FFTW plans: sizes, round trip, the DFT convention, moves, and concurrent planning.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include "signal/fft.hpp"

using namespace grainwave::signal;

TEST(SignalFft, NextFastSizeHasOnlySmallPrimeFactors) {
  EXPECT_EQ(next_fast_size(0), 1u);
  EXPECT_EQ(next_fast_size(1), 1u);
  EXPECT_EQ(next_fast_size(11), 12u);
  EXPECT_EQ(next_fast_size(1000), 1000u);
  EXPECT_EQ(next_fast_size(1001), 1008u);  // 2^4 3^2 7
  EXPECT_EQ(next_fast_size(8191), 8192u);
}

TEST(SignalFft, ForwardFollowsFftwSignConventionAndInverseIsNormalised) {
  // x = cos(2 pi 3 n / N): X_3 = N/2; a one-sample delay multiplies X_k by exp(-2 pi i k / N).
  const std::size_t n = 48;
  RealFft fft(n);
  std::vector<double> x(n), delayed(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = std::cos(2 * std::numbers::pi * 3 * i / n);
    delayed[i] = std::cos(2 * std::numbers::pi * 3 * (i - 1.0) / n);
  }
  const std::vector<Complex> spectrum = fft.forward(x);
  ASSERT_EQ(spectrum.size(), n / 2 + 1);
  EXPECT_NEAR(spectrum[3].real(), n / 2.0, 1e-12);
  EXPECT_NEAR(std::abs(spectrum[2]), 0.0, 1e-12);
  const Complex ratio = fft.forward(delayed)[3] / spectrum[3];
  EXPECT_NEAR(std::arg(ratio), -2 * std::numbers::pi * 3 / n, 1e-12);
  // The same plan, reused, gives the series back.
  const std::vector<double> back = fft.inverse(spectrum);
  for (std::size_t i = 0; i < n; ++i) EXPECT_NEAR(back[i], x[i], 1e-13);
}

TEST(SignalFft, ZeroPadsShorterInputAndRejectsLonger) {
  RealFft fft(16);
  const std::vector<double> impulse{1.0};
  for (const Complex& c : fft.forward(impulse))
    EXPECT_NEAR(std::abs(c - Complex{1.0, 0.0}), 0, 1e-15);
  const std::vector<double> too_long(17, 1.0);
  EXPECT_THROW(fft.forward(too_long), std::invalid_argument);
  const std::vector<Complex> wrong(5);
  EXPECT_THROW(fft.inverse(wrong), std::invalid_argument);
}

TEST(SignalFft, MovedPlanStillWorks) {
  RealFft a(32);
  RealFft b(std::move(a));
  EXPECT_EQ(b.size(), 32u);
  RealFft c(8);
  c = std::move(b);
  EXPECT_EQ(c.size(), 32u);
  const std::vector<double> x(32, 2.0);
  EXPECT_NEAR(c.forward(x)[0].real(), 64.0, 1e-12);
}

TEST(SignalFft, PlansCanBeCreatedAndUsedFromManyThreads) {
  // The planner is serialised by a mutex; each thread owns its plans.
  std::vector<std::thread> threads;
  std::vector<double> errors(4, 1.0);
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([t, &errors] {
      double worst = 0.0;
      for (int round = 0; round < 50; ++round) {
        const std::size_t n = next_fast_size(64 + 7 * static_cast<std::size_t>(round + t));
        RealFft fft(n, round == 0 ? PlanRigor::measure : PlanRigor::estimate);
        std::vector<double> x(n);
        for (std::size_t i = 0; i < n; ++i) x[i] = std::sin(0.1 * i * (t + 1));
        const std::vector<double> back = fft.inverse(fft.forward(x));
        for (std::size_t i = 0; i < n; ++i) worst = std::max(worst, std::abs(back[i] - x[i]));
      }
      errors[t] = worst;
    });
  }
  for (std::thread& th : threads) th.join();
  for (double e : errors) EXPECT_LT(e, 1e-12);
}

TEST(SignalFft, WisdomRoundTripsThroughAFile) {
  RealFft planned(96, PlanRigor::measure);
  const std::string path = ::testing::TempDir() + "/grainwave_fftw_wisdom";
  EXPECT_TRUE(export_wisdom(path));
  EXPECT_TRUE(import_wisdom(path));
  EXPECT_FALSE(import_wisdom(::testing::TempDir() + "/no_such_wisdom_file"));
}
