#pragma once
// The lifecycle every component follows: configure (read config, create endpoints) -> activate (start
// timers) -> deactivate (stop, publish a last status). Errors are values; a failed step stops start-up.
#include <string>

#include "cf/common/clock.hpp"
#include "cf/common/config.hpp"
#include "cf/common/result.hpp"
#include "cf/components/event_loop.hpp"
#include "cf/components/participant.hpp"

namespace cf {

struct ComponentContext {
  const Config& config;
  Participant& participant;
  EventLoop& loop;
  const Clock& clock;
};

class Component {
 public:
  virtual ~Component() = default;
  virtual Status configure() = 0;
  virtual Status activate() = 0;
  virtual void deactivate() = 0;
};

}  // namespace cf
