#include "core/io/modes/accuracy.h"

#include <gtest/gtest.h>

#include <cmath>

namespace adsbtrack::modes {
namespace {

TEST(Accuracy, NinetyFivePercentRadiusOfACircularGaussianIs2Point4477Sigma) {
  EXPECT_NEAR(kHorizontal95ToSigma, std::sqrt(-2.0 * std::log(0.05)), 1e-15);
  // P(|e| <= R) for a 2-D Gaussian with unit sigma per axis is 1 - exp(-R^2 / 2).
  EXPECT_NEAR(1.0 - std::exp(-kHorizontal95ToSigma * kHorizontal95ToSigma / 2.0), 0.95, 1e-12);
}

TEST(Accuracy, NacpGivesTheEpuTable) {
  const double nm = 1852.0;
  const double epu[] = {0.0, 10 * nm, 4 * nm, 2 * nm, 1 * nm, 0.5 * nm, 0.3 * nm, 0.1 * nm,
                        0.05 * nm, 30.0, 10.0, 3.0};
  EXPECT_FALSE(EpuFromNacpM(0));
  for (int nac_p = 1; nac_p <= 11; ++nac_p) {
    ASSERT_TRUE(EpuFromNacpM(nac_p)) << nac_p;
    EXPECT_DOUBLE_EQ(*EpuFromNacpM(nac_p), epu[nac_p]) << nac_p;
    EXPECT_DOUBLE_EQ(*SigmaFromNacpM(nac_p), epu[nac_p] / 2.4477468306808164);
  }
  for (int reserved : {12, 13, 14, 15, -1}) EXPECT_FALSE(SigmaFromNacpM(reserved)) << reserved;
  EXPECT_NEAR(*SigmaFromNacpM(9), 12.256, 1e-3);  // 30 m / 2.4477
}

TEST(Accuracy, NucpGivesTheRcuTable) {
  EXPECT_FALSE(RcuFromNucpM(0));
  EXPECT_DOUBLE_EQ(*RcuFromNucpM(9), 3.0);
  EXPECT_DOUBLE_EQ(*RcuFromNucpM(8), 10.0);
  EXPECT_DOUBLE_EQ(*RcuFromNucpM(7), 92.6);
  EXPECT_DOUBLE_EQ(*RcuFromNucpM(6), 185.2);
  EXPECT_DOUBLE_EQ(*RcuFromNucpM(5), 463.0);
  EXPECT_DOUBLE_EQ(*RcuFromNucpM(4), 926.0);
  EXPECT_DOUBLE_EQ(*RcuFromNucpM(3), 1852.0);
  EXPECT_DOUBLE_EQ(*RcuFromNucpM(2), 9260.0);
  EXPECT_DOUBLE_EQ(*RcuFromNucpM(1), 18520.0);
  EXPECT_FALSE(RcuFromNucpM(10));
  EXPECT_DOUBLE_EQ(*SigmaFromNucpM(9), 3.0 / kHorizontal95ToSigma);
}

TEST(Accuracy, NacvGivesTheVelocityBoundTable) {
  EXPECT_FALSE(SigmaFromNacvMps(0));
  EXPECT_DOUBLE_EQ(*HfomrFromNacvMps(1), 10.0);
  EXPECT_DOUBLE_EQ(*HfomrFromNacvMps(2), 3.0);
  EXPECT_DOUBLE_EQ(*HfomrFromNacvMps(3), 1.0);
  EXPECT_DOUBLE_EQ(*HfomrFromNacvMps(4), 0.3);
  for (int reserved : {5, 6, 7}) EXPECT_FALSE(SigmaFromNacvMps(reserved));
  EXPECT_NEAR(*SigmaFromNacvMps(1), 4.0854, 1e-4);
}

TEST(Accuracy, TypeCodeGivesNucp) {
  EXPECT_EQ(NucpFromTypeCode(9), 9);
  EXPECT_EQ(NucpFromTypeCode(11), 7);
  EXPECT_EQ(NucpFromTypeCode(18), 0);
  EXPECT_EQ(NucpFromTypeCode(20), 9);
  EXPECT_EQ(NucpFromTypeCode(21), 8);
  EXPECT_EQ(NucpFromTypeCode(22), 0);
  EXPECT_FALSE(NucpFromTypeCode(19));
  EXPECT_FALSE(NucpFromTypeCode(5));
}

TEST(Accuracy, TypeCodeAndSupplementsGiveNic) {
  EXPECT_FALSE(NicFromTypeCode(11, 0, true, true));  // no NIC in version 0
  EXPECT_EQ(NicFromTypeCode(9, 2, false, false), 11);
  EXPECT_EQ(NicFromTypeCode(11, 2, true, true), 9);
  EXPECT_EQ(NicFromTypeCode(11, 2, false, false), 8);
  EXPECT_FALSE(NicFromTypeCode(11, 2, true, false));
  EXPECT_EQ(NicFromTypeCode(13, 2, false, true), 6);
  EXPECT_EQ(NicFromTypeCode(13, 2, true, true), 6);
  EXPECT_FALSE(NicFromTypeCode(13, 2, true, false));
  EXPECT_EQ(NicFromTypeCode(16, 2, true, true), 3);
  EXPECT_EQ(NicFromTypeCode(16, 2, false, false), 2);
  // Version 1: one supplement, the B argument unused.
  EXPECT_EQ(NicFromTypeCode(11, 1, true, false), 9);
  EXPECT_EQ(NicFromTypeCode(16, 1, false, true), 2);
  EXPECT_EQ(NicFromTypeCode(13, 1, true, false), 6);
  EXPECT_EQ(NicFromTypeCode(20, 1, false, false), 11);
  EXPECT_EQ(NicFromTypeCode(22, 2, false, false), 0);
}

TEST(Accuracy, PositionSigmaUsesNucpForVersion0AndNacpAfter) {
  Accuracy accuracy;
  EXPECT_FALSE(HorizontalPositionSigmaM(accuracy));
  accuracy.nuc_p = 7;  // before any TC 31: read as version 0
  EXPECT_DOUBLE_EQ(*HorizontalPositionSigmaM(accuracy), 92.6 / kHorizontal95ToSigma);
  accuracy.nac_p = 10;  // a TC 29 (version 2 only) says NACp 10
  EXPECT_DOUBLE_EQ(*HorizontalPositionSigmaM(accuracy), 10.0 / kHorizontal95ToSigma);
  accuracy.version = 0;  // a TC 31 says version 0: NUCp again
  EXPECT_DOUBLE_EQ(*HorizontalPositionSigmaM(accuracy), 92.6 / kHorizontal95ToSigma);
  accuracy.version = 2;
  accuracy.nuc_p.reset();
  EXPECT_DOUBLE_EQ(*HorizontalPositionSigmaM(accuracy), 10.0 / kHorizontal95ToSigma);
  accuracy.nac_p = 0;  // unknown category
  EXPECT_FALSE(HorizontalPositionSigmaM(accuracy));
  accuracy.nac_p.reset();
  EXPECT_FALSE(HorizontalPositionSigmaM(accuracy));
}

TEST(Accuracy, VelocitySigmaComesFromNacv) {
  Accuracy accuracy;
  EXPECT_FALSE(HorizontalVelocitySigmaMps(accuracy));
  accuracy.nac_v = 2;
  EXPECT_DOUBLE_EQ(*HorizontalVelocitySigmaMps(accuracy), 3.0 / kHorizontal95ToSigma);
  accuracy.nac_v = 0;
  EXPECT_FALSE(HorizontalVelocitySigmaMps(accuracy));
}

TEST(Accuracy, BroadcastSigmasNameTheCategoryTheyCameFrom) {
  Accuracy accuracy;
  EXPECT_FALSE(BroadcastSigmasOf(accuracy).position.known());
  accuracy.nuc_p = 7;  // no version heard: NUCp
  accuracy.nac_v = 2;
  BroadcastSigmas sigmas = BroadcastSigmasOf(accuracy);
  EXPECT_EQ(sigmas.position.category, BroadcastCategory::kNucp);
  EXPECT_EQ(sigmas.position.value, 7);
  EXPECT_DOUBLE_EQ(sigmas.position.sigma, 92.6 / kHorizontal95ToSigma);
  EXPECT_EQ(sigmas.velocity.category, BroadcastCategory::kNacv);
  EXPECT_DOUBLE_EQ(sigmas.velocity.sigma, 3.0 / kHorizontal95ToSigma);
  accuracy.version = 0;  // version 0: NUCp and NUCr
  EXPECT_EQ(BroadcastSigmasOf(accuracy).velocity.category, BroadcastCategory::kNucr);
  accuracy.version = 2;
  accuracy.nac_p = 9;
  sigmas = BroadcastSigmasOf(accuracy);
  EXPECT_EQ(BroadcastSigmaLabel(sigmas.position), "NACp 9");
  EXPECT_DOUBLE_EQ(sigmas.position.sigma, 30.0 / kHorizontal95ToSigma);
  EXPECT_EQ(BroadcastSigmaLabel(sigmas.velocity), "NACv 2");
  accuracy.nac_v = 0;  // unknown
  EXPECT_EQ(BroadcastSigmaLabel(BroadcastSigmasOf(accuracy).velocity), "estimate");
}

}  // namespace
}  // namespace adsbtrack::modes
