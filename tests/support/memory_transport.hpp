// An in-memory Transport for tests: `MemoryNetwork net(3)` gives endpoints net.endpoint(0..2),
// each with its own inbox, usable from different threads. A rank can be cut off (its sends and
// the sends to it fail) or muted (its sends fail), to test the error paths of the dispatcher and
// the worker loop without mpirun.
#pragma once

#include <chrono>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <vector>

#include "common/cluster/transport.hpp"

namespace snakebot::testing {

class MemoryNetwork {
 public:
  explicit MemoryNetwork(int size) {
    for (int r = 0; r < size; ++r)
      endpoints_.push_back(std::make_unique<Endpoint>(*this, r));
  }
  Transport& endpoint(int rank) { return *endpoints_.at(static_cast<std::size_t>(rank)); }
  int size() const { return static_cast<int>(endpoints_.size()); }
  // From now on every send from or to `rank` fails.
  void cut_off(int rank) {
    std::lock_guard lock(mutex_);
    endpoints_.at(static_cast<std::size_t>(rank))->cut = true;
  }
  // From now on every send from `rank` fails (messages to it still arrive).
  void mute(int rank) {
    std::lock_guard lock(mutex_);
    endpoints_.at(static_cast<std::size_t>(rank))->muted = true;
  }
  // Waits until `rank` has taken every message sent to it so far (at most `limit`; false if not
  // by then). What it does with the last one may still be under way.
  bool wait_until_drained(int rank, std::chrono::milliseconds limit) {
    std::unique_lock lock(mutex_);
    Endpoint& e = *endpoints_.at(static_cast<std::size_t>(rank));
    return e.taken.wait_for(lock, limit, [&] { return e.inbox.empty(); });
  }
  // Messages sent so far with `tag` to `dest`.
  int sent(int dest, int tag) {
    std::lock_guard lock(mutex_);
    int n = 0;
    for (const auto& [d, t] : log_)
      n += d == dest && t == tag ? 1 : 0;
    return n;
  }

 private:
  class Endpoint final : public Transport {
   public:
    Endpoint(MemoryNetwork& net, int rank) : net_(net), rank_(rank) {}
    int rank() const override { return rank_; }
    int size() const override { return net_.size(); }
    bool send(int dest, int tag, std::string_view bytes) override {
      std::lock_guard lock(net_.mutex_);
      if (dest < 0 || dest >= net_.size()) return false;
      Endpoint& to = *net_.endpoints_[static_cast<std::size_t>(dest)];
      if (cut || muted || to.cut) return false;
      to.inbox.push_back(Message{rank_, tag, std::vector<char>(bytes.begin(), bytes.end())});
      net_.log_.emplace_back(dest, tag);
      to.ready.notify_all();
      return true;
    }
    std::optional<Message> receive(long timeout_ms) override {
      std::unique_lock lock(net_.mutex_);
      const auto has_mail = [&] { return !inbox.empty(); };
      if (timeout_ms < 0)
        ready.wait(lock, has_mail);
      else if (!ready.wait_for(lock, std::chrono::milliseconds(timeout_ms), has_mail))
        return std::nullopt;
      Message m = std::move(inbox.front());
      inbox.pop_front();
      taken.notify_all();
      return m;
    }

    bool cut = false;
    bool muted = false;
    std::deque<Message> inbox;
    std::condition_variable ready;
    std::condition_variable taken;  // a message left the inbox

   private:
    MemoryNetwork& net_;
    int rank_;
  };

  std::mutex mutex_;
  std::vector<std::unique_ptr<Endpoint>> endpoints_;
  std::vector<std::pair<int, int>> log_;  // (dest, tag) of every message sent
};

}  // namespace snakebot::testing
