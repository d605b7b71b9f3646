// The configurations' tables: reading and checking, names, dynamic_reconfigure's view, the log line.
#include <gtest/gtest.h>

#include <algorithm>

#include "aabb_body_filter/filter_config.hpp"
#include "aabb_body_filter/publisher_config.hpp"
#include "aabb_body_filter/tuning.hpp"
#include "aabb_body_filter/unknown_params.hpp"

using namespace aabb_body_filter;

namespace
{
std::string errorOf(const std::function<void()>& f)
{
  try
  {
    f();
  }
  catch (const ParamError& e)
  {
    return e.what();
  }
  return "";
}

bool contains(const std::vector<std::string>& names, const std::string& name)
{
  return std::find(names.begin(), names.end(), name) != names.end();
}
}  // namespace

// A value of the wrong type for the row: a dict for everything but a map of numbers.
template <typename Config>
void expectEveryRowRead()
{
  for (const auto& spec : Config::table())
  {
    const ParamValue wrong = spec.kind == ParamKind::NumberMap ? ParamValue::of(std::string("x"))
                                                               : ParamValue::dict({});
    try
    {
      Config::fromParams({{spec.name, wrong}});
      ADD_FAILURE() << spec.name << " took a value of the wrong type";
    }
    catch (const ParamError& e)
    {
      EXPECT_EQ(std::string(e.what()).rfind("~" + spec.name + ": ", 0), 0u) << e.what();
    }
  }
}

TEST(ParamTable, EveryRowIsReadAndNamedOnce)
{
  expectEveryRowRead<FilterConfig>();
  expectEveryRowRead<PublisherConfig>();
  const std::vector<std::string> names = FilterConfig::parameterNames();
  for (const std::string& name : names)
    EXPECT_EQ(std::count(names.begin(), names.end(), name), 1) << name;
  EXPECT_EQ(FilterConfig::tunableNames(),
            (std::vector<std::string>{"stamp_offset", "motion_tolerance", "max_aabb_age", "on_missing_aabb", "invert", "shadow_test",
                                      "max_shadow_distance", "range_tolerance", "min_range", "beam_divergence",
                                      "ray_padding"}));
  EXPECT_EQ(PublisherConfig::tunableNames(), (std::vector<std::string>{"tolerance", "padding_scale", "shape_padding"}));
}

TEST(ParamTable, DefaultsAreTheMembersInitialValues)
{
  const ParamMap v = FilterConfig().values();
  EXPECT_EQ(v.at("sweep_stamp").text, "start");
  EXPECT_EQ(v.at("on_missing_aabb").text, "drop");
  EXPECT_EQ(v.at("scan_removed_value").text, "nan");
  EXPECT_EQ(v.at("queue_size").integer, 1);
  EXPECT_EQ(v.at("max_aabb_age").number, 1.0);
  const FilterConfig read = FilterConfig::fromParams(v);
  EXPECT_EQ(read.describe(), FilterConfig().describe()) << "the values read back as they are";
}

TEST(ParamTable, ChoicesAreEnumsInside)
{
  const FilterConfig c = FilterConfig::fromParams(
      {{"sweep_stamp", ParamValue::of(std::string("end"))}, {"on_missing_aabb", ParamValue::of(std::string("pass"))}});
  EXPECT_EQ(c.sweep_stamp, Sweep::End);
  EXPECT_EQ(c.on_missing_aabb, OnMissing::Pass);
  EXPECT_EQ(errorOf([] { FilterConfig::fromParams({{"sweep_stamp", ParamValue::of(std::string("middle"))}}); }),
            "~sweep_stamp: got 'middle' (a string); expected one of 'start', 'end'");
}

TEST(ParamTable, WrongTypesAndRangesNameParameterValueAndExpectation)
{
  EXPECT_EQ(errorOf([] { FilterConfig::fromParams({{"queue_size", ParamValue::of(2.7)}}); }),
            "~queue_size: got 2.7 (a double); expected an integer in [1, 100]");
  EXPECT_EQ(errorOf([] { PublisherConfig::fromParams({{"tolerance", ParamValue::of(0.05)}}); }),
            "~tolerance: got 0.05 (a double); expected a list of 3 numbers in [0.0, 10.0] m");
  EXPECT_EQ(errorOf([] { PublisherConfig::fromParams({{"mode", ParamValue::of(std::string("points"))}}); }),
            "~frames: got [] (a list); expected at least one frame in ~mode 'points' (the frames the box encloses)");
}

TEST(ParamTable, OnlyTunablesChangeWhileRunning)
{
  const FilterConfig c;
  EXPECT_EQ(c.retuned({{"invert", ParamValue::of(true)}}).invert, true);
  EXPECT_EQ(errorOf([&] { c.retuned({{"queue_size", ParamValue::of(int64_t(2))}}); }),
            "~queue_size: got 2 (an integer); expected no change while the node runs (tunable: stamp_offset, motion_tolerance, max_aabb_age, "
            "on_missing_aabb, invert, shadow_test, max_shadow_distance, range_tolerance, min_range, beam_divergence, ray_padding)");
}

TEST(ParamTable, ReconfigureSplitsAListOfThreeIntoAxes)
{
  PublisherConfig c;
  c.tolerance = {0.1, 0.2, 0.3};
  const ParamMap v = c.reconfigureValues();
  EXPECT_EQ(v.size(), 5u);  // tolerance_x, _y, _z, padding_scale, shape_padding
  EXPECT_EQ(v.at("tolerance_y").number, 0.2);
  EXPECT_EQ(v.at("padding_scale").number, 1.0);
  ParamMap requested = v;
  requested["tolerance_z"] = ParamValue::of(0.5);
  requested["groups"] = ParamValue::of(std::string("ignored"));
  const ParamMap changes = PublisherConfig::fromReconfigure(requested);
  EXPECT_EQ(changes.size(), 3u);
  EXPECT_EQ(c.retuned(changes).tolerance, (std::vector<double>{0.1, 0.2, 0.5}));
}

TEST(ParamTable, DescribeGivesEveryValueWithItsUnit)
{
  const std::string line = FilterConfig().describe();
  for (const std::string& name : FilterConfig::parameterNames())
    EXPECT_NE(line.find(name + " "), std::string::npos) << name;
  EXPECT_NE(line.find("max_aabb_age 1.000 s"), std::string::npos) << line;
  EXPECT_NE(line.find("sweep_stamp start"), std::string::npos) << line;
  EXPECT_TRUE(contains(PublisherConfig::parameterNames(), "boxes"));
}

TEST(Tuning, TheFirstCallOnlyReadsAndARefusedRequestChangesNothing)
{
  Tuning<FilterConfig> tuning{FilterConfig()};
  ReconfigureAnswer a = tuning.reconfigure({{"invert", ParamValue::of(true)}});
  EXPECT_EQ(a.log, "");
  EXPECT_EQ(a.values.at("invert").boolean, false) << "the server's first call reads what the node started with";
  a = tuning.reconfigure({{"invert", ParamValue::of(true)}});
  EXPECT_TRUE(tuning.current()->invert);
  EXPECT_EQ(a.log.rfind("retuned: ", 0), 0u) << a.log;
  a = tuning.reconfigure({{"on_missing_aabb", ParamValue::of(std::string("sometimes"))}});
  EXPECT_TRUE(a.refused);
  EXPECT_EQ(a.values.at("on_missing_aabb").text, "drop");
  EXPECT_EQ(a.log, "dynamic_reconfigure: ~on_missing_aabb: got 'sometimes' (a string); expected one of 'drop', 'pass'; "
                   "keeping the previous values");
}

TEST(ParamTable, AMistypedNameIsToldWithTheNameMeant)
{
  const std::vector<std::string> known = FilterConfig::knownNames();
  EXPECT_EQ(unknownParameters(known, {"max_aabb_ag", "invert", "zzz", "ray_paddng"}),
            (std::vector<std::string>{"~max_aabb_ag (did you mean ~max_aabb_age?)", "~zzz",
                                      "~ray_paddng (did you mean ~ray_padding?)"}));
  EXPECT_EQ(unknownParametersLine({"~a", "~b"}), "unknown parameters, ignored: ~a, ~b");
  EXPECT_EQ(unknownParametersLine({}), "");
  // dynamic_reconfigure writes a list of three back as three sliders
  const std::vector<std::string> publisher = PublisherConfig::knownNames();
  EXPECT_TRUE(unknownParameters(publisher, {"tolerance", "tolerance_x", "tolerance_z"}).empty());
}
