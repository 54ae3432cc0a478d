// svs/app/uat_replay.h — `svs run --uat FILE`: a dump978 or Stratux capture
// replayed as a live FIS-B receiver. Each uplink becomes the GDL90 uplink
// message (0x07) a receiver (Stratux, a dump978 + GDL90 bridge) sends, decoded
// by the datalink's own Ingest into the StateStore when it falls due, so its
// NEXRAD blocks arrive over time and are counted with the source's messages
// and errors. Paced by the capture's own times where it has them (dump978-fa's
// ";t=" trailer, a Stratux "TIME," prefix: line i due at t_i - t_first), else
// at a nominal rate of uplinks per second (a downlink or a bad line goes with
// the uplink before it). A malformed line is a bad_text error of the source,
// an uplink of the wrong size a bad_length one; neither ends the replay.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "svs/app/nexrad_weather.h"
#include "svs/core/result.h"
#include "svs/datalink/ingest.h"
#include "svs/datalink/state_store.h"

namespace svs::app {

// UAT's frame is one second and a ground station uplinks once a frame.
inline constexpr double kUatNominalUplinksPerS = 1.0;

class UatReplay {
 public:
  // Reads and schedules the capture; adds its source ("uat:PATH", GDL90's priority) to the store.
  static Result<std::unique_ptr<UatReplay>> open(const std::string& path, double nominal_uplinks_per_s,
                                                 datalink::StateStore& store);

  // Publishes every line due by elapsed_s (seconds since the replay started), received at `now`.
  void feed(double elapsed_s, TimePoint now);
  bool finished() const { return next_ == lines_.size(); }

  struct Progress {
    std::uint64_t lines = 0, uplinks = 0, downlinks = 0, bad_lines = 0;  // in the capture
    std::uint64_t fed_lines = 0, fed_uplinks = 0;                        // published so far
    bool timed = false;        // paced by the capture's times (else the nominal rate)
    double duration_s = 0.0;   // due time of the last line
  };
  const Progress& progress() const { return progress_; }
  datalink::SourceId source() const { return source_; }

 private:
  UatReplay(datalink::StateStore& store, datalink::SourceId source);

  datalink::StateStore& store_;
  datalink::SourceId source_;
  datalink::Ingest ingest_;
  std::vector<UatLine> lines_;
  std::vector<double> due_s_;
  std::size_t next_ = 0;
  Progress progress_;
};

}  // namespace svs::app
