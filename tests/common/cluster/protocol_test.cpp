#include "common/cluster/protocol.hpp"
#include "support/input_error.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/base/errors.hpp"
#include "common/cluster/envelope.hpp"
#include "common/genome/genome_xml.hpp"
#include "support/random_genome.hpp"

namespace snakebot {
namespace {

using ::testing::HasSubstr;

using testing::input_error_of;

TEST(Protocol, RequestRoundTrip) {
  TrialRequest r;
  r.spec = TrialSpec{SceneSpec{SceneKind::Corridor, Terrain::Rough, 123456789012345ULL},
                     18446744073709551615ULL};
  r.genome_xml = "<genome version=\"1\">\n  <x/>\n</genome>\n";
  const TrialRequest back = decode_request(encode_request(r), "test");
  EXPECT_EQ(back.spec, r.spec);
  EXPECT_EQ(back.genome_xml, r.genome_xml);
}

TEST(Protocol, AJobSendsTheGenomeTextItCarriesOrWritesTheSameBytes) {
  Rng rng = derive_rng(5, 0, 0, 0, StreamPurpose::Test);
  const Genome g = testing::random_genome(rng);
  const TrialSpec spec{SceneSpec{SceneKind::Corridor, Terrain::Smooth, 4}, 9};
  const std::string xml = genome_to_xml(g);
  const std::string written = encode_job(TrialJob{.genome = &g, .trial = spec});
  EXPECT_EQ(written, encode_request(TrialRequest{spec, xml}));
  EXPECT_EQ(encode_job(TrialJob{.genome = &g, .trial = spec, .genome_xml = &xml}), written);
  // The text carried is sent as it is, not written again from the genome.
  const std::string other = "<genome version=\"2\"/>\n";
  EXPECT_EQ(decode_request(encode_job(TrialJob{.genome = &g, .trial = spec, .genome_xml = &other}),
                           "test")
                .genome_xml,
            other);
}

TEST(Protocol, ResultRoundTripIsBitExact) {
  TrialResult r;
  r.fitness = 0.1 + 0.2;
  r.progress_m = -1e-300;
  r.distance_m = 13.371234567890123;
  r.peak_progress_m = std::nextafter(2.0, 3.0);
  r.peak_height_m = 0.1 + 0.7;
  r.sensor_activations = 4321;
  r.control_steps = 400;
  r.simulated_s = 16.0;
  r.status = TrialStatus::Unstable;
  r.message = "joint 3 pulled apart\nsecond line";
  r.pose_hash = 0xfedcba9876543210ULL;
  EXPECT_EQ(decode_result(encode_result(r), "test"), r);
  r.status = TrialStatus::Escaped;
  r.peak_height_m = std::nextafter(0.9, 0.0);
  r.message = "t = 3.20 s: segment 0 rose above the walls' height to centre z (m) = 0.901";
  const TrialResult back = decode_result(encode_result(r), "test");
  EXPECT_EQ(back, r);
  EXPECT_EQ(back.status, TrialStatus::Escaped);
  EXPECT_EQ(back.peak_height_m, r.peak_height_m);
  // A trial that ended at the corridor's exit carries the time, bit for bit.
  r.status = TrialStatus::Ok;
  r.message.clear();
  r.exit_time_s = 0.1 * 93;
  EXPECT_EQ(decode_result(encode_result(r), "test"), r);
  EXPECT_THAT(encode_result(r), HasSubstr(" exit="));
  r.exit_time_s.reset();
  EXPECT_THAT(encode_result(r), HasSubstr(" exit=none"));
  EXPECT_EQ(decode_result(encode_result(r), "test"), r);
}

TEST(Protocol, MalformedMessagesNameTheProblem) {
  EXPECT_THAT(input_error_of([] { decode_request("", "msg"); }), HasSubstr("empty trial message"));
  EXPECT_THAT(input_error_of([] { decode_request("result status=ok\n", "msg"); }),
              HasSubstr("expected a \"trial\" message"));
  EXPECT_THAT(input_error_of([] {
                decode_request("trial scene=moon terrain=smooth map_seed=1 trial_seed=2\n<g/>",
                               "msg");
              }),
              HasSubstr("unknown scene \"moon\""));
  EXPECT_THAT(input_error_of(
                  [] { decode_request("trial scene=plain terrain=smooth map_seed=1\n<g/>", "m"); }),
              HasSubstr("\"trial_seed\" is missing"));
  EXPECT_THAT(input_error_of([] {
                decode_request("trial scene=plain terrain=smooth map_seed=x1 trial_seed=2\n<g/>",
                               "m");
              }),
              HasSubstr("not a number"));
  EXPECT_THAT(input_error_of([] {
                decode_request("trial scene=plain terrain=smooth map_seed=1 trial_seed=2\n", "m");
              }),
              HasSubstr("without a genome"));
  EXPECT_THAT(input_error_of([] { decode_result("result status=ok fitness=1\n", "reply"); }),
              HasSubstr("reply: field \"progress\" is missing"));
  EXPECT_THAT(input_error_of([] {
                decode_result(
                    "result status=ok fitness=1 progress=0 distance=0 peak=0 "
                    "activations=0 steps=1 simulated=0.04 hash=1\n",
                    "reply");
              }),
              HasSubstr("reply: field \"height\" is missing"));
  EXPECT_THAT(input_error_of([] { decode_result("result status=climbed fitness=1\n", "r"); }),
              HasSubstr("unknown status \"climbed\""));
}

TEST(Envelope, RoundTripAndMalformed) {
  const std::string s = seal(42, "payload\nwith lines");
  const Envelope e = open(std::vector<char>(s.begin(), s.end()), "m");
  EXPECT_EQ(e.id, 42u);
  EXPECT_EQ(e.payload, "payload\nwith lines");
  const std::string bad = "4x2\nbody";
  EXPECT_THAT(input_error_of([&] { open(std::vector<char>(bad.begin(), bad.end()), "rank 3"); }),
              HasSubstr("rank 3: malformed message: bad job id"));
  EXPECT_THROW(open(std::vector<char>{}, "m"), InputError);
  EXPECT_FALSE(e.sender_usage);
}

TEST(Envelope, AReplyCarriesItsWorkersUsageBitIdentical) {
  const ProcessUsage u{12.345678901234567, 19.12109375};
  const std::string s = seal(7, "result\n", u);
  const Envelope e = open(std::vector<char>(s.begin(), s.end()), "m");
  EXPECT_EQ(e.id, 7u);
  EXPECT_EQ(e.payload, "result\n");
  ASSERT_TRUE(e.sender_usage);
  EXPECT_EQ(*e.sender_usage, u);
  for (const std::string bad : {"7 usage=1\nx", "7 usage=1,\nx", "7 usage=-1,2\nx",
                                "7 usage=nan,2\nx", "7 use=1,2\nx", "7 \nx", " usage=1,2\nx"})
    EXPECT_THAT(input_error_of([&] { open(std::vector<char>(bad.begin(), bad.end()), "rank 2"); }),
                HasSubstr("rank 2: malformed message: bad "))
        << bad;
}

}  // namespace
}  // namespace snakebot
