#include "cohort/hw/cognachrome/calibration.hpp"

#include <algorithm>
#include <cmath>

namespace cohort::hw::cognachrome {
namespace {

double focal_px(double fov_rad) { return (kColumns / 2.0) / std::tan(fov_rad / 2.0); }

}  // namespace

double blob_size_at_1m(double diameter_m, double fov_rad) {
  return std::sqrt(runtime::kPi) / 2.0 * focal_px(fov_rad) * diameter_m;
}

VisionCalibration::VisionCalibration() {
  const char* colours[kChannels] = {"red", "green", "blue"};
  for (std::size_t i = 0; i < kChannels; ++i) {
    channels[i].colour = runtime::Label(colours[i]);
    channels[i].size_at_1m = blob_size_at_1m(kNomad150Diameter_m, fov_rad);
  }
}

void add_blobs(const Frame& frame, const VisionCalibration& c, double camera_heading_rad, double age_s,
               runtime::Perception& out) {
  const double f = focal_px(c.fov_rad);
  // A teammate's channel: its largest blob is the teammate (the others, glints).
  std::array<int, kChannels> largest{};
  for (const Blob& b : frame.view())
    if (const int k = channel_index(b.channel); k >= 0) largest[static_cast<std::size_t>(k)] = std::max(largest[static_cast<std::size_t>(k)], b.size);
  std::array<bool, kChannels> given{};
  for (const Blob& b : frame.view()) {
    const int k = channel_index(b.channel);
    if (k < 0 || b.size <= 0) continue;
    const auto ki = static_cast<std::size_t>(k);
    const ChannelCalibration& ch = c.channels[ki];
    if (ch.robot_id >= 0 && (b.size != largest[ki] || given[ki])) continue;
    given[ki] = true;
    // Columns grow to the right; a bearing is + to the left.
    const double bearing = std::atan((kColumns / 2.0 - (b.column + 0.5)) / f);
    const double range_m = ch.size_at_1m / b.size;
    const runtime::Vec2 offset = range_m * runtime::unit_vector(camera_heading_rad + bearing);
    if (ch.robot_id >= 0) {
      runtime::TeammateReading t;
      t.id = ch.robot_id;
      t.offset_m = offset;
      t.age_s = age_s;
      out.teammates.push_back(t);
    } else {
      runtime::ObjectReading o;
      o.kind = runtime::Label("object");
      o.colour = ch.colour;
      o.offset_m = offset;
      out.objects.push_back(o);
    }
  }
}

}  // namespace cohort::hw::cognachrome
