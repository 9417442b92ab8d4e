// The worker ranks' loop: wait (without spinning) for a job from the master, run it, reply;
// until the master says Stop. Jobs sent ahead wait in order; a Cancel skips those not started.
#pragma once

#include <functional>
#include <string>
#include <string_view>

#include "common/cluster/transport.hpp"

namespace snakebot {

// The handler turns a request into its reply and reports the request's failures inside it. What
// it throws all the same (a bug) becomes the reply "error: <what>": no exception crosses a
// transport call, and the worker goes on.
using RequestHandler = std::function<std::string(std::string_view request)>;

enum class ServeOutcome { Stopped, LostMaster };

// Serves jobs from rank 0 of `transport` until Stop (LostMaster when receiving or replying
// fails). Jobs are answered in the order they came. A Cancel answers every job received and
// not started with Skipped (same id, no payload). Messages with another tag are ignored.
// SIGTERM/SIGUSR1 do not end the loop: the master, which gets them too, finishes its batch and
// sends Stop, so every rank ends cleanly.
ServeOutcome serve_jobs(Transport& transport, const RequestHandler& handler);

}  // namespace snakebot
