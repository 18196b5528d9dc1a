#include "core/pipeline/plan_correction_deltas.hpp"

#include <iterator>

namespace mvp {

std::map<std::uint64_t, SE3> keyframeDeltas(const PlanCorrectionMessage& correction,
                                            const std::vector<std::uint64_t>& keyframes) {
  std::map<std::uint64_t, SE3> listed;
  for (const PlanCorrectionMessage::Moved& moved : correction.keyframes) {
    listed[moved.keyframe] = moved.after * moved.before.inverse();
  }
  std::map<std::uint64_t, SE3> deltas;
  if (listed.empty()) return deltas;
  for (const std::uint64_t id : keyframes) {
    if (const SE3* motion = latestMotionAtOrBefore(listed, id)) deltas[id] = *motion;
  }
  return deltas;
}

const SE3* latestMotionAtOrBefore(const std::map<std::uint64_t, SE3>& motions, std::uint64_t id) {
  const auto after = motions.upper_bound(id);
  return after == motions.begin() ? nullptr : &std::prev(after)->second;
}

}  // namespace mvp
