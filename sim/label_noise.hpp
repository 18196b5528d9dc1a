#pragma once
// Label noise of a panoptic segmenter on fisheye site images: wall labels bleed into the floor and the
// ceiling (and back) along their boundaries by a band whose width varies smoothly along the boundary,
// and random blobs get a wrong class. Deterministic per seed.
#include <cstdint>
#include <opencv2/core.hpp>

#include "sim/scenario.hpp"

namespace mvp::sim {

// `threads` only splits the work: the result is the same for any count.
void applyLabelNoise(const LabelNoiseParams& params, std::uint64_t seed, int threads, cv::Mat* labels);

}  // namespace mvp::sim
