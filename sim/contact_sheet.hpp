#pragma once
// A contact sheet of a written dataset: for a few frames spread over the sequence, both cameras' images
// and the same images with their semantic labels overlaid in colour (for looking at what was rendered).
#include <string>

namespace mvp::sim {

void writeContactSheet(const std::string& dataset_dir, const std::string& png_path, int frames = 4);

}  // namespace mvp::sim
