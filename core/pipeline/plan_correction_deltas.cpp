#include "core/pipeline/plan_correction_deltas.hpp"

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
    auto it = listed.upper_bound(id);
    if (it == listed.begin()) continue;  // older than every listed keyframe
    deltas[id] = std::prev(it)->second;
  }
  return deltas;
}

}  // namespace mvp
