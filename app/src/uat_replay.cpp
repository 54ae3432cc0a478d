// uat_replay.cpp — a dump978 / Stratux capture as a live, paced FIS-B source
// (svs/app/uat_replay.h).
#include "svs/app/uat_replay.h"

#include <algorithm>

#include "svs/datalink/gdl90.h"

namespace svs::app {

UatReplay::UatReplay(datalink::StateStore& store, datalink::SourceId source)
    : store_(store), source_(source), ingest_(store, datalink::Protocol::kGdl90, source) {}

Result<std::unique_ptr<UatReplay>> UatReplay::open(const std::string& path, double nominal_uplinks_per_s,
                                                   datalink::StateStore& store) {
  if (!(nominal_uplinks_per_s > 0.0)) return make_error(ErrorCode::kConfig, "--uat-rate must be > 0 uplinks per second");
  auto read = read_uat_lines(path);
  if (!read) return read.error();
  const datalink::SourceId id = store.add_source(
      {"uat:" + path, datalink::default_priority(datalink::Protocol::kGdl90), 0.0, datalink::Protocol::kGdl90});
  std::unique_ptr<UatReplay> r(new UatReplay(store, id));
  r->lines_ = std::move(read->lines);
  Progress& p = r->progress_;
  p.lines = read->total_lines;
  const auto first_time = std::find_if(r->lines_.begin(), r->lines_.end(), [](const UatLine& l) { return l.t_s.has_value(); });
  p.timed = first_time != r->lines_.end();
  double due = 0.0, last_time = p.timed ? *first_time->t_s : 0.0;
  std::uint64_t uplink_index = 0;
  for (const UatLine& line : r->lines_) {
    const bool uplink = line.parsed && line.parsed->uplink;
    if (!line.parsed) ++p.bad_lines;
    else if (uplink) ++p.uplinks;
    else ++p.downlinks;
    if (p.timed) {
      // A line without a time goes with the one before; time never runs back (a clock step in the capture).
      if (line.t_s) last_time = std::max(last_time, *line.t_s);
      due = last_time - *first_time->t_s;
    } else if (uplink) {
      due = static_cast<double>(uplink_index++) / nominal_uplinks_per_s;
    }
    r->due_s_.push_back(due);
  }
  p.duration_s = r->due_s_.empty() ? 0.0 : r->due_s_.back();
  return r;
}

void UatReplay::feed(double elapsed_s, TimePoint now) {
  for (; next_ < lines_.size() && due_s_[next_] <= elapsed_s + 1e-9; ++next_) {
    const UatLine& line = lines_[next_];
    ++progress_.fed_lines;
    if (!line.parsed) {
      store_.count_error(source_, datalink::DecodeError::kBadText);
      continue;
    }
    if (!line.parsed->uplink) continue;  // ADS-B downlinks: not FIS-B
    ++progress_.fed_uplinks;
    datalink::Gdl90Uplink u;
    if (line.parsed->bytes.size() != u.payload.size()) {
      store_.count_error(source_, datalink::DecodeError::kBadLength);
      continue;
    }
    std::copy(line.parsed->bytes.begin(), line.parsed->bytes.end(), u.payload.begin());
    ingest_.datagram(datalink::gdl90_frame(datalink::gdl90_encode_uplink(u)), now);
  }
}

}  // namespace svs::app
