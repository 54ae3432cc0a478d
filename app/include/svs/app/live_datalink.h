// The live datalink of `svs run` ([datalink] udp / can): receive threads that
// decode into the frame loop's StateStore.
#pragma once

#include <memory>

#include "svs/core/result.h"
#include "svs/datalink/state_store.h"
#include "svs/datalink/transport.h"
#include "svs/app/config.h"

namespace svs::app {

Result<std::unique_ptr<datalink::Datalink>> start_live_datalink(const app::Config& cfg, datalink::StateStore& store);

}  // namespace svs::app
