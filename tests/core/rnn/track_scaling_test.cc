// Models centred on the track's own noise estimate (core/rnn/track_scaling.h): the names, the
// feature scale, the rescaled normalisation, a zero-output network running as `filter`'s
// default, the trainer's scale-free statistics, and the trainer's forward pass equal to the
// inference provider on a track-centred model.
#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>
#include <vector>

#include "core/util/errors.h"
#include "core/rnn/model_file.h"
#include "core/rnn/rnn_noise_provider.h"
#include "core/rnn/track_scaling.h"
#include "core/track/run_imm.h"
#include "core/noise/track_noise_estimate.h"
#include "tests/support/noisy_turn.h"
#include "tuning/rnn_trainer.h"

namespace adsbtrack::rnn {
namespace {

// NoisyTurn without a velocity bias.
CartesianTrack NoisyTurn(double sigma_m, double sigma_mps, int steps, unsigned seed) {
  return testing::NoisyTurn(sigma_m, sigma_mps, 0.0, steps, seed);
}

RnnModel SmallModel(FeatureSet features, SigmaBase base) {
  RnnModel model;
  NetworkShape shape;
  shape.input_dim = FeatureDimension(features);
  shape.hidden = 8;
  shape.fc = 4;
  model.weights = InitialiseWeights(shape, 7);
  model.normalisation.mean = Eigen::VectorXd::LinSpaced(shape.input_dim, -0.5, 0.5);
  model.normalisation.std = Eigen::VectorXd::LinSpaced(shape.input_dim, 1.0, 2.0);
  model.sigma_mapping = SigmaMapping::WithFactor(NoiseParameters<double>().Flat(), 10.0);
  model.training.Set("features", Json(FeatureSetName(features)));
  model.training.Set("sigma_base", Json(SigmaBaseName(base)));
  return model;
}

TEST(SigmaBase, NamesParseAndTheModelRecordIsChecked) {
  EXPECT_EQ(ParseSigmaBase("model"), SigmaBase::kModel);
  EXPECT_EQ(ParseSigmaBase("track"), SigmaBase::kTrack);
  EXPECT_STREQ(SigmaBaseName(SigmaBase::kTrack), "track");
  EXPECT_THROW(ParseSigmaBase("Track"), std::invalid_argument);
  RnnModel model = SmallModel(FeatureSet::kPaper, SigmaBase::kTrack);
  EXPECT_EQ(ModelSigmaBase(model, "m.json"), SigmaBase::kTrack);
  model.training = Json::Object();  // models written before the entry existed
  EXPECT_EQ(ModelSigmaBase(model, "m.json"), SigmaBase::kModel);
  model.training.Set("sigma_base", Json(3.0));
  try {
    ModelSigmaBase(model, "m.json");
    FAIL() << "a number was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("training.sigma_base"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("m.json"), std::string::npos);
  }
  model.training.Set("sigma_base", Json("tracks"));
  EXPECT_THROW(ModelSigmaBase(model, "m.json"), InputError);
}

TEST(TrackScaling, DividesThePositionAndVelocityEntriesByTheObservationSigmas) {
  Eigen::Matrix<double, 6, 1> r_sigma;
  r_sigma << 3.0, 4.0, 5.0, 0.3, 0.4, 0.5;
  const FeatureSet features = ParseFeatureSet("paper+innov+nis+speed");
  const Eigen::VectorXd scale = FeatureScale(features, r_sigma);
  ASSERT_EQ(scale.size(), 15);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(scale(i), r_sigma(i)) << i;      // paper
    EXPECT_EQ(scale(6 + i), r_sigma(i)) << i;  // innov
  }
  for (int i = 12; i < 15; ++i) EXPECT_EQ(scale(i), 1.0) << i;  // nis, speed

  const RnnModel model = SmallModel(features, SigmaBase::kTrack);
  NoiseParameters<double> base;
  base.r_sigma = r_sigma;
  base.sigma_vw.setConstant(2.0);
  const TrackScaling scaling = ScalingFor(model, features, SigmaBase::kTrack, base);
  EXPECT_EQ(scaling.mapping.base_sigma, base.Flat());
  EXPECT_EQ(scaling.mapping.log_range, model.sigma_mapping.log_range);
  EXPECT_EQ(scaling.base.Flat(), base.Flat());
  const Eigen::VectorXd feature = Eigen::VectorXd::LinSpaced(15, -7.0, 9.0);
  const Eigen::VectorXd expected =
      ((feature.cwiseQuotient(scale) - model.normalisation.mean).array() /
       model.normalisation.std.array())
          .matrix();
  EXPECT_LT((scaling.normalisation.Apply(feature) - expected).cwiseAbs().maxCoeff(), 1e-12);

  const TrackScaling own = ScalingFor(model, features, SigmaBase::kModel, base);
  EXPECT_EQ(own.mapping.base_sigma, model.sigma_mapping.base_sigma);
  EXPECT_EQ(own.normalisation.mean, model.normalisation.mean);
  EXPECT_EQ(own.base.Flat(), model.sigma_mapping.base_sigma);
}

// With zero heads the network's output is u = 0 exactly, so every sigma is its base: a
// track-centred model then runs as the constant filter on the track's own estimate, which is
// `filter`'s default.
TEST(TrackScaling, AZeroOutputNetworkIsTheFilterOnTheTracksEstimate) {
  RnnModel model = SmallModel(FeatureSet::kPaper, SigmaBase::kTrack);
  for (auto* block : {&model.weights.head_qcv_w, &model.weights.head_qcj_w,
                      &model.weights.head_r_w}) {
    block->setZero();
  }
  model.weights.head_qcv_b.setZero();
  model.weights.head_qcj_b.setZero();
  model.weights.head_r_b.setZero();
  const CartesianTrack track = NoisyTurn(35.0, 2.0, 400, 3);
  const FilterRun rnn = RunRnnFilter(track, model, FeatureSet::kPaper, ImmSettings(), RunOptions());
  ConstantNoise provider(EstimateTrackNoise(track).noise);
  const FilterRun constant = RunImm(track, ImmSettings(), RunOptions(), &provider);
  ASSERT_EQ(rnn.rows.size(), constant.rows.size());
  for (size_t k = 0; k < rnn.rows.size(); ++k) {
    ASSERT_EQ(rnn.rows[k].state, constant.rows[k].state) << k;
  }
  EXPECT_NE(EstimateTrackNoise(track).noise.r_sigma(0), NoiseParameters<double>().r_sigma(0));
}

// The statistics of the scaled position features do not depend on the noise level; those of
// the raw features grow with it. The velocity features are not asserted: on a steady turn the
// track estimate's velocity sigma is not identified (the likelihood fit gives the velocity
// changes to the process noise and the velocity sigma falls to its lower bound at either noise
// level, core/noise/cv_axis_likelihood.h), so their scaled spread grows with the noise.
TEST(TrackScaling, TheTrainersStatisticsAreScaleFree) {
  const std::vector<CartesianTrack> quiet = {NoisyTurn(10.0, 0.5, 1500, 4)};
  const std::vector<CartesianTrack> loud = {NoisyTurn(60.0, 3.0, 1500, 4)};
  const ImmParameters empirical;
  const RunOptions options;
  const InputNormalisation quiet_track =
      ComputeNormalisation(quiet, empirical, FeatureSet::kPaper, options, SigmaBase::kTrack);
  const InputNormalisation loud_track =
      ComputeNormalisation(loud, empirical, FeatureSet::kPaper, options, SigmaBase::kTrack);
  const InputNormalisation quiet_model =
      ComputeNormalisation(quiet, empirical, FeatureSet::kPaper, options, SigmaBase::kModel);
  const InputNormalisation loud_model =
      ComputeNormalisation(loud, empirical, FeatureSet::kPaper, options, SigmaBase::kModel);
  // Positions: within a half of each other where the raw spread grows sixfold (1.39 and 1.41
  // on x and y at this seed).
  for (int i = 0; i < 6; ++i) {
    const double track_ratio = loud_track.std(i) / quiet_track.std(i);
    const double model_ratio = loud_model.std(i) / quiet_model.std(i);
    std::printf("feature %d: spread ratio %.3f scaled, %.3f raw\n", i, track_ratio, model_ratio);
    EXPECT_GT(model_ratio, 4.0) << i;
    if (i >= 3) continue;
    EXPECT_GT(track_ratio, 0.67) << i;
    EXPECT_LT(track_ratio, 1.5) << i;
  }
}

TEST(TrackScaling, TheTrainersForwardPassIsTheProvidersOnATrackCentredModel) {
  const std::vector<CartesianTrack> train = {NoisyTurn(20.0, 1.0, 200, 5),
                                             NoisyTurn(50.0, 2.5, 200, 6)};
  const std::vector<CartesianTrack> val = {NoisyTurn(30.0, 1.5, 150, 7)};
  const CartesianTrack test = NoisyTurn(80.0, 4.0, 240, 8);
  const ImmParameters empirical;
  RnnTrainerOptions options;
  options.features = ParseFeatureSet("paper+innov+nis");
  options.sigma_base = SigmaBase::kTrack;
  options.shape.hidden = 12;
  options.shape.fc = 8;
  options.epochs = 1;
  options.learning_rate = 3e-3;
  options.seed = 3;
  options.progress = false;
  const RnnTrainingResult trained = TrainRnn(train, val, empirical, options);
  const RnnModel loaded = ModelFromJson(ModelToJson(trained.model), "m.json");
  ASSERT_EQ(ModelSigmaBase(loaded, "m.json"), SigmaBase::kTrack);
  const FilterRun run =
      RunRnnFilter(test, loaded, options.features, TrainedImmSettings(loaded, "m"), options.run);
  const std::vector<Vector6d> forward =
      TrainingForwardEstimates(test, loaded, empirical, options.features, options.run);
  ASSERT_EQ(forward.size(), run.rows.size());
  double largest = 0.0;
  for (size_t k = 0; k < forward.size(); ++k) {
    largest = std::max(largest, (forward[k] - run.rows[k].state).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(largest, 1e-3);
  // The first window runs on the test track's estimate, not on the model's stored base.
  const auto estimate = EstimateTrackNoise(test).noise.Flat();
  EXPECT_EQ(run.sigmas[0], estimate);
  EXPECT_NE(run.sigmas[0], loaded.sigma_mapping.base_sigma);
}

}  // namespace
}  // namespace adsbtrack::rnn
