// The typed payloads of master/worker messages (inside common/cluster/envelope.hpp's envelope),
// encoded and decoded here only: a trial request carries the scene, the trial seed and the
// serialized genome (XML); a reply carries the trial's result. Text, one header line of key=value
// fields, numbers written to read back bit-identical.
#pragma once

#include <string>
#include <string_view>

#include "common/trial/batch_evaluator.hpp"
#include "common/trial/trial_result.hpp"
#include "common/trial/trial_spec.hpp"

namespace snakebot {

struct TrialRequest {
  TrialSpec spec;
  std::string genome_xml;
};

std::string encode_request(const TrialRequest& r);
// The request of a batch evaluator's job: its trial and its genome as XML (the job's
// TrialJob::genome_xml if it carries it, else written here; the same bytes either way).
std::string encode_job(const TrialJob& job);
// Throws InputError naming `source` on a malformed request.
TrialRequest decode_request(std::string_view payload, const std::string& source);

std::string encode_result(const TrialResult& r);
// Throws InputError naming `source` on a malformed reply.
TrialResult decode_result(std::string_view payload, const std::string& source);

}  // namespace snakebot
