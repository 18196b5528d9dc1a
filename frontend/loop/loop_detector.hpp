#pragma once
// Loop detection (ORB-SLAM3's place recognition, on a multi-camera rig): every keyframe's ORB words (of
// all its cameras together) enter a keyframe database; a new keyframe queries it for keyframes that look
// alike but are neither its covisible neighbours nor of the last `min_age_s`, scoring at least as well
// as its least similar covisible neighbour does (a revisit must resemble it as much as its own
// surroundings). Each candidate is verified geometrically: the keyframe's features of both fisheyes are
// matched to the points of the candidate's region and its body pose found from those matches by the
// relocalization (non-central absolute pose in RANSAC on bearings, then local-map tracking). The pose in
// the candidate region says where the keyframe is by the old map; the difference to where it is now is
// the drift the loop corrects. A second, earlier keyframe must see the same difference (consistency,
// which ORB-SLAM3 checks on covisible keyframes), and, the map being gravity-aligned, the difference must
// be a yaw and a shift with nearly no roll or pitch. Within one map a candidate must also lie near where the
// map puts the keyframe (`search_radius_m`): the word scores alone barely tell places apart on a site whose
// rooms look alike, and a place farther than the drift bound could not be a loop anyway.
//
// The same query finds the places of earlier maps (map merging through place recognition): a keyframe of
// a map started after a tracking loss that verifies against an earlier map's points says where the new
// map lies in the old one's frame. Both maps being gravity-aligned, that difference may be any yaw and
// shift but must have nearly no tilt.
//
// The caller holds the maps' shared locks (see map.hpp).
#include <memory>
#include <optional>
#include <set>

#include "core/config/config.hpp"
#include "frontend/map/map.hpp"
#include "frontend/place_recognition/keyframe_database.hpp"
#include "frontend/place_recognition/orb_vocabulary.hpp"
#include "frontend/tracking/relocalization.hpp"

namespace mvp {

struct LoopDetectionParams {
  // Ours: a revisit is a place left at least this long ago (at walking speed, ~15 m of path), so the
  // keyframes just behind the rig never count as one even when covisibility misses them.
  double min_age_s = 15.0;
  int max_candidates = 3;          // per query, best scores first (ORB-SLAM3 keeps 3)
  // Queries in a row whose candidates' regions overlap before one is verified (ORB-SLAM2: 3); the
  // verification is the costly part (~0.05 s each), most single candidates are look-alikes.
  int consistent_queries = 3;
  int score_neighbours = 10;       // covisible keyframes whose least score is the bar
  int region_keyframes = 10;       // the candidate and its best covisible ones: the points verified against
  int min_inliers = 40;            // ORB-SLAM3: 40 matches after the guided search of a loop
  double max_tilt_deg = 2.0;       // roll/pitch of the difference: gravity-aligned maps differ in yaw only
  double max_shift_m = 5.0;        // ours: more drift than this after one revisit means a wrong place
  double max_yaw_deg = 20.0;
  // Ours: a same-map candidate keyframe within this of the query keyframe (0: anywhere). The drift bound
  // (max_shift_m) plus how far apart two keyframes seeing one place stand (a few metres). On floor_1 the
  // scores of right and wrong places were all 0.21-0.23, so the three best were chance picks from the
  // whole map and the one true loop was found by luck in one run of two.
  double search_radius_m = 8.0;
  // The earlier keyframe's difference within this of the first's.
  double consistency_m = 0.15;
  double consistency_deg = 1.0;
  RelocalizationParams verification;

  // Keys: min_age_s, max_candidates, consistent_queries, score_neighbours, region_keyframes, min_inliers, max_tilt_deg,
  // max_shift_m, max_yaw_deg, search_radius_m, consistent_queries, consistency_m, consistency_deg, verification {relocalization keys}.
  static LoopDetectionParams fromConfig(const ConfigNode& node);
};

// `keyframe` and its best covisible keyframes, `count` in all: a loop's region on either side.
std::vector<KeyFrameId> keyFrameRegion(const Map& map, KeyFrameId keyframe, int count);

// A verified loop: keyframe `current` (now at T_world_current) is at T_world_current_by_loop by the map
// around `loop`, in the frame of map `loop_map` (the current keyframe's own map, or an earlier one).
struct DetectedLoop {
  KeyFrameId current = 0;
  KeyFrameId loop = 0;
  MapId loop_map = 0;
  double score = 0.0;
  std::size_t inliers = 0;
  SE3 T_world_current_by_loop;
};

struct LoopDetectionCounts {
  std::size_t queries = 0, candidates = 0, verifications = 0, verified = 0, refused_geometry = 0, refused_consistency = 0;
};

class LoopDetector {
 public:
  LoopDetector(std::shared_ptr<const OrbVocabulary> vocabulary, const LoopDetectionParams& params);

  // Adds (or replaces) the keyframe's words; the database is shared by every map of the atlas.
  void add(const KeyFrame& keyframe);
  void erase(KeyFrameId keyframe) { database_.erase(keyframe); }
  // The loop `keyframe` closes in `map`, or the place of one of the `earlier` maps it revisits, if one is
  // verified. `tracking` refines verified poses.
  std::optional<DetectedLoop> detect(const Map& map, KeyFrameId keyframe, const std::vector<const Map*>& earlier,
                                     const Rig& rig, const LocalMapTrackingParams& tracking);
  const LoopDetectionCounts& counts() const { return counts_; }

 private:
  std::optional<SE3> verify(const Map& map, const KeyFrame& query, const std::vector<MapPointId>& region,
                            const Rig& rig, const LocalMapTrackingParams& tracking, std::size_t* inliers) const;
  // Nearly no tilt and, within one map (`bounded`), a yaw and a shift (at `position`, the keyframe's)
  // within the bounds.
  bool plausible(const SE3& difference, const Eigen::Vector3d& position, bool bounded) const;

  std::shared_ptr<const OrbVocabulary> vocabulary_;
  LoopDetectionParams params_;
  KeyFrameDatabase database_;
  struct ConsistentGroup {
    std::set<KeyFrameId> keyframes;
    int count = 0;
  };
  std::vector<ConsistentGroup> groups_;  // the last query's candidate regions
  // A place the query verified where the keyframe before it found no pose: the keyframe after it may
  // confirm it instead (once it tracks the old points it is covisible with the place, which then is no
  // candidate any more).
  struct Unconfirmed {
    KeyFrameId query = 0;
    KeyFrameId candidate = 0;
    MapId map = 0;
    double score = 0.0;
    std::set<KeyFrameId> region;
    SE3 difference;
  };
  std::optional<Unconfirmed> unconfirmed_;
  // The loop the keyframe before `query` left unconfirmed, verified for `query` against the same region.
  std::optional<DetectedLoop> confirmPending(const Map& map, const KeyFrame& query, const std::vector<const Map*>& earlier,
                                             const Rig& rig, const LocalMapTrackingParams& tracking);
  // Whether two verified differences (by_loop * T_world_imu^-1) of consecutive keyframes agree.
  bool agree(const SE3& earlier, const SE3& later, const Eigen::Vector3d& position) const;
  LoopDetectionCounts counts_;
};

}  // namespace mvp
