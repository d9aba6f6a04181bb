#pragma once
// What a component's own executable and the host of several share at start-up and stop (internal to the
// kit).
#include <string>

#include "cf/common/config.hpp"
#include "cf/common/result.hpp"
#include "cf/components/event_loop.hpp"
#include "cf/components/participant.hpp"

namespace cf {

// The participant a component's configuration asks for (its dds.* keys).
Result<Participant::Options> participant_options(const Config& config, const std::string& name, int domain);

// One line on how the loop's periodic timers kept up (in wall time too: at K times real time a
// scheduling delay of d wall seconds is K*d of mission time).
void log_lateness(const EventLoop::Lateness& l, double rate);

}  // namespace cf
