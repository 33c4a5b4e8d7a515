// LastPointCache (tuning/last_point_cache.h): a repeated Jacobian request at the same
// point is answered from memory with the wrapped function's exact values; residual-only
// calls, other points and failed evaluations always reach the wrapped function.
#include "tuning/last_point_cache.h"

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace adsbtrack {
namespace {

// r_i = exp(x_0 * i) + x_1^2 for i = 0..3; counts its Jet and double evaluations.
struct Counted {
  int* jet_calls;
  int* double_calls;
  template <typename T>
  bool operator()(const T* x, T* r) const {
    if constexpr (std::is_same_v<T, double>) {
      ++*double_calls;
    } else {
      ++*jet_calls;
    }
    if (!(x[0] < 10.0)) return false;  // the "filter diverged" case
    for (int i = 0; i < 4; ++i) r[i] = exp(x[0] * double(i)) + x[1] * x[1];
    return true;
  }
};

using CountedCost = ceres::AutoDiffCostFunction<Counted, 4, 2>;

TEST(LastPointCache, RepeatedJacobianAtTheSamePointIsTheWrappedFunctionsOwn) {
  int jets = 0, doubles = 0;
  CountedCost reference(new Counted{&jets, &doubles});
  LastPointCache cached(new CountedCost(new Counted{&jets, &doubles}));
  ASSERT_EQ(cached.num_residuals(), 4);
  ASSERT_EQ(cached.parameter_block_sizes(), std::vector<int32_t>{2});

  const double x[] = {0.3, -1.7};
  const double* parameters[] = {x};
  double r_expected[4], j_expected[8];
  double* j_expected_out[] = {j_expected};
  ASSERT_TRUE(reference.Evaluate(parameters, r_expected, j_expected_out));
  jets = 0;
  doubles = 0;

  for (int repeat = 0; repeat < 3; ++repeat) {
    double r[4] = {}, j[8] = {};
    double* j_out[] = {j};
    ASSERT_TRUE(cached.Evaluate(parameters, r, j_out));
    for (int i = 0; i < 4; ++i) EXPECT_EQ(r[i], r_expected[i]);
    for (int i = 0; i < 8; ++i) EXPECT_EQ(j[i], j_expected[i]);
  }
  EXPECT_EQ(jets, 1);  // one real pass, two answers from memory
  EXPECT_EQ(cached.cache_hits(), 2);

  double r[4];
  ASSERT_TRUE(cached.Evaluate(parameters, r, nullptr));  // residuals only: the double pass
  EXPECT_EQ(doubles, 1);
  double* no_block[] = {nullptr};  // no block wanted: passed through as it is
  ASSERT_TRUE(cached.Evaluate(parameters, r, no_block));
  EXPECT_EQ(jets, 2);  // (autodiff still runs its Jet pass)
  EXPECT_EQ(cached.cache_hits(), 2);

  const double y[] = {0.3, std::nextafter(-1.7, 0.0)};  // another point, one ulp away
  const double* other[] = {y};
  double j[8];
  double* j_out[] = {j};
  ASSERT_TRUE(cached.Evaluate(other, r, j_out));
  EXPECT_EQ(jets, 3);
  ASSERT_TRUE(cached.Evaluate(parameters, r, j_out));  // the first point again: recomputed
  EXPECT_EQ(jets, 4);
  EXPECT_EQ(j[0], j_expected[0]);
}

TEST(LastPointCache, AFailedEvaluationIsNotRemembered) {
  int jets = 0, doubles = 0;
  LastPointCache cached(new CountedCost(new Counted{&jets, &doubles}));
  const double bad[] = {20.0, 0.0};
  const double* parameters[] = {bad};
  double r[4], j[8];
  double* j_out[] = {j};
  EXPECT_FALSE(cached.Evaluate(parameters, r, j_out));
  EXPECT_FALSE(cached.Evaluate(parameters, r, j_out));
  EXPECT_EQ(jets, 2);
  EXPECT_EQ(cached.cache_hits(), 0);
}

}  // namespace
}  // namespace adsbtrack
