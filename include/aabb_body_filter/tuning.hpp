// A node's configuration while it runs: read by every thread, changed by dynamic_reconfigure.
#pragma once

#include <memory>
#include <mutex>
#include <string>

#include "aabb_body_filter/params.hpp"

namespace aabb_body_filter
{
// The answer to one dynamic_reconfigure call: the values in force (names as the .cfg has them) and
// a line to log ('' for the first call).
struct ReconfigureAnswer
{
  ParamMap values;
  std::string log;
  bool refused = false;  // the request was checked as at start-up and refused; nothing changed
};

template <typename Config>
class Tuning
{
public:
  explicit Tuning(const Config& config) : config_(std::make_shared<const Config>(config)) {}

  // The configuration in force, unchanged for as long as the caller holds it.
  std::shared_ptr<const Config> current() const
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return config_;
  }

  // Config::retuned(changes) from now on, or throws ParamError and keeps the configuration.
  Config retune(const ParamMap& changes)
  {
    std::lock_guard<std::mutex> lock(mutex_);  // two requests at once: neither is lost
    config_ = std::make_shared<const Config>(config_->retuned(changes));
    return *config_;
  }

  // dynamic_reconfigure's server calls back once at start to read the values the node started with;
  // every later call asks for a change.
  ReconfigureAnswer reconfigure(const ParamMap& requested)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ReconfigureAnswer answer;
    if (started_)
    {
      try
      {
        config_ = std::make_shared<const Config>(config_->retuned(Config::fromReconfigure(requested)));
        answer.log = "retuned: " + config_->describe();
      }
      catch (const ParamError& e)
      {
        answer.log = std::string("dynamic_reconfigure: ") + e.what() + "; keeping the previous values";
        answer.refused = true;
      }
    }
    started_ = true;
    answer.values = config_->reconfigureValues();
    return answer;
  }

private:
  mutable std::mutex mutex_;
  std::shared_ptr<const Config> config_;
  bool started_ = false;
};

}  // namespace aabb_body_filter
