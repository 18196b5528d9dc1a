// Camera model costs per call, with the Hilti cam0 Kannala-Brandt parameters (embedded: benchmarks must
// not depend on ../shared) and the EuRoC cam0 pinhole-radtan ones.
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/camera/kannala_brandt.hpp"
#include "core/camera/pinhole_radtan.hpp"

namespace {

const mvp::KannalaBrandt& hiltiCam0() {
  static const mvp::KannalaBrandt camera(1472, 1440, {461.6399, 459.7153, 732.9461, 720.5411},
                                         {0.034429, -0.021555, 0.0031293, -0.00053570});
  return camera;
}

// Points spread over the field of view, up to 95 degrees off-axis.
std::vector<Eigen::Vector3d> wideFieldPoints() {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 64; ++i) {
    const double theta = (95.0 * M_PI / 180.0) * (i % 16) / 15.0;
    const double phi = 2.0 * M_PI * (i / 16) / 4.0 + 0.3;
    points.emplace_back(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
  }
  return points;
}

void BM_KannalaBrandtProjectWithJacobian(benchmark::State& state) {
  const auto points = wideFieldPoints();
  Eigen::Vector2d uv;
  Eigen::Matrix<double, 2, 3> J;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(hiltiCam0().project(points[i++ % points.size()], &uv, &J));
    benchmark::DoNotOptimize(J);
  }
}
BENCHMARK(BM_KannalaBrandtProjectWithJacobian);

void BM_KannalaBrandtUnproject(benchmark::State& state) {
  std::vector<Eigen::Vector2d> pixels;
  for (const auto& p : wideFieldPoints()) {
    Eigen::Vector2d uv;
    hiltiCam0().project(p, &uv);
    pixels.push_back(uv);
  }
  Eigen::Vector3d bearing;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(hiltiCam0().unproject(pixels[i++ % pixels.size()], &bearing));
    benchmark::DoNotOptimize(bearing);
  }
}
BENCHMARK(BM_KannalaBrandtUnproject);

void BM_PinholeRadtanUnproject(benchmark::State& state) {
  const mvp::PinholeRadtan camera(752, 480, {458.654, 457.296, 367.215, 248.375},
                                  {-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05});
  Eigen::Vector3d bearing;
  double u = 0.0;
  for (auto _ : state) {
    u = u > 700.0 ? 20.0 : u + 13.0;
    benchmark::DoNotOptimize(camera.unproject(Eigen::Vector2d(u, 240.0 + 0.2 * u), &bearing));
  }
}
BENCHMARK(BM_PinholeRadtanUnproject);

}  // namespace
