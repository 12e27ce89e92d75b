// RSEC's settings: nonsense refused naming the field; the policy tables'
// names parse and print.
#include "rsec/core/contraction/rsec_settings.h"

#include <gtest/gtest.h>

#include "rsec/core/base/settings_error.h"

namespace rsec {
namespace {

TEST(RsecSettings, RejectsNonsenseAndParsesNames) {
  RsecSettings s;
  s.drift = -0.1;
  EXPECT_THROW(s.validate(), SettingsError);
  s.drift = 0.1;
  s.target_compression = 0.5;
  EXPECT_THROW(s.validate(), SettingsError);
  EXPECT_EQ(parseEdgeOrder("compressibility"), EdgeOrder::Compressibility);
  EXPECT_EQ(toString(ContractionPoint::Endpoint), "endpoint");
  EXPECT_THROW(parseContractionPoint("centre"), SettingsError);
}

TEST(RsecSettings, ThePolicyTablesSayWhatEachChoiceNeeds) {
  EXPECT_EQ(policyOf(EdgeOrder::DegSum).rekey, Rekey::CommonNeighbours);
  EXPECT_TRUE(policyOf(EdgeOrder::Clearance).needsClearances());
  EXPECT_TRUE(policyOf(ContractionPoint::Random).random);
  EXPECT_EQ(policyOf(ContractionPoint::Endpoint).fractions().size(), 2u);
  EXPECT_EQ(edgeOrderNames().size(), 5u);
  EXPECT_NE(edgeOrderChoices().find("deg_sum (low degree sum first)"), std::string::npos);
  RelaxedSettings relaxed;
  EXPECT_EQ(relaxed.relax, 2u);
  relaxed.relax = 0;
  EXPECT_THROW(relaxed.validate(), SettingsError);
}

TEST(RsecSettings, RefusesNonsenseStretches) {
  RsecSettings s;
  s.relax_stretch = 0.9;
  EXPECT_THROW(s.validate(), SettingsError);
  s.relax_stretch = 1.5;
  s.max_stretch = std::numeric_limits<double>::infinity();
  EXPECT_THROW(s.validate(), SettingsError);
  s.max_stretch = 1.0;
  EXPECT_NO_THROW(s.validate());
}

}  // namespace
}  // namespace rsec
