#include "perception/region_extractor.h"

#include <algorithm>

namespace uchile::perception {

RegionExtractor::RegionExtractor() = default;

namespace {

std::int32_t FindRoot(std::vector<Run>& runs, std::int32_t i) {
  std::int32_t root = i;
  while (runs[root].label != root) root = runs[root].label;
  while (runs[i].label != root) {  // path compression
    const std::int32_t next = runs[i].label;
    runs[i].label = root;
    i = next;
  }
  return root;
}

}  // namespace

void RegionExtractor::Segment(const YuvImage& image, const ColourTable& table, Output* output) {
  const std::size_t n = static_cast<std::size_t>(image.width) * image.height;
  output->width = image.width;
  output->height = image.height;
  output->segmented.resize(n);
  const std::uint8_t* lut = table.data();
  const std::uint8_t *y = image.y.data(), *u = image.u.data(), *v = image.v.data();
  std::uint8_t* out = output->segmented.data();
  for (std::size_t i = 0; i < n; ++i) out[i] = lut[ColourTable::PixelIndex(y[i], u[i], v[i])];
}

void RegionExtractor::Update(const YuvImage& image, const ColourTable& table, Output* output) {
  const int width = image.width, height = image.height;
  const std::size_t n = static_cast<std::size_t>(width) * height;
  output->width = width;
  output->height = height;
  output->segmented.resize(n);
  // Worst case one run per pixel: sized once, then only the count changes.
  if (output->runs.capacity() < n) output->runs.reserve(n);
  if (output->regions.capacity() < n) output->regions.reserve(n);
  if (overlap_.size() < n) overlap_.resize(n);
  if (region_of_root_.size() < n) region_of_root_.resize(n);
  output->runs.clear();
  output->regions.clear();
  const std::uint8_t* lut = table.data();
  const bool* foreground = params_.foreground.data();
  std::vector<Run>& runs = output->runs;

  // §2.1 + §2.2: classify each pixel and close a run wherever the class changes.
  for (int row = 0; row < height; ++row) {
    const std::size_t base = static_cast<std::size_t>(row) * width;
    const std::uint8_t *y = image.y.data() + base, *u = image.u.data() + base,
                       *v = image.v.data() + base;
    std::uint8_t* out = output->segmented.data() + base;
    std::uint8_t current = lut[ColourTable::PixelIndex(y[0], u[0], v[0])];
    out[0] = current;
    int start = 0;
    for (int x = 1; x < width; ++x) {
      const std::uint8_t c = lut[ColourTable::PixelIndex(y[x], u[x], v[x])];
      out[x] = c;
      if (c != current) {
        if (foreground[current]) {
          runs.push_back({static_cast<std::int16_t>(start), static_cast<std::int16_t>(row),
                          static_cast<std::int16_t>(x - start), current,
                          static_cast<std::int32_t>(runs.size())});
        }
        current = c;
        start = x;
      }
    }
    if (foreground[current]) {
      runs.push_back({static_cast<std::int16_t>(start), static_cast<std::int16_t>(row),
                      static_cast<std::int16_t>(width - start), current,
                      static_cast<std::int32_t>(runs.size())});
    }
  }

  // §2.3: merge each run with the same-class runs of the row above that overlap it.
  const std::int32_t num_runs = static_cast<std::int32_t>(runs.size());
  std::int32_t above_begin = 0, above_end = 0;  // runs of the previous row
  std::int32_t i = 0;
  while (i < num_runs) {
    const int row = runs[i].y;
    std::int32_t row_end = i;
    while (row_end < num_runs && runs[row_end].y == row) ++row_end;
    if (above_begin < above_end && runs[above_begin].y != row - 1) above_begin = above_end;
    std::int32_t a = above_begin;
    for (std::int32_t r = i; r < row_end; ++r) {
      overlap_[r] = 0;
      const int x0 = runs[r].x, x1 = runs[r].x + runs[r].length;  // [x0, x1)
      while (a < above_end && runs[a].x + runs[a].length <= x0) ++a;
      for (std::int32_t b = a; b < above_end && runs[b].x < x1; ++b) {
        if (runs[b].colour != runs[r].colour) continue;
        overlap_[r] += std::min(x1, runs[b].x + runs[b].length) - std::max(x0, int{runs[b].x});
        const std::int32_t root_b = FindRoot(runs, b), root_r = FindRoot(runs, r);
        if (root_b == root_r) continue;
        // The earlier run stays the root, so roots are always already numbered below.
        if (root_b < root_r) {
          runs[root_r].label = root_b;
        } else {
          runs[root_b].label = root_r;
        }
      }
    }
    above_begin = i;
    above_end = row_end;
    i = row_end;
  }

  // §2.4: resolve every run to its root (before any label is renumbered), then
  // number the roots in run order and accumulate the descriptors.
  for (std::int32_t r = 0; r < num_runs; ++r) runs[r].label = FindRoot(runs, r);
  std::vector<Region>& regions = output->regions;
  for (std::int32_t r = 0; r < num_runs; ++r) {
    Run& run = runs[r];
    const std::int32_t root = run.label;
    std::int32_t region_index;
    if (root == r) {
      region_index = static_cast<std::int32_t>(regions.size());
      region_of_root_[r] = region_index;
      Region region;
      region.colour = static_cast<ColourClass>(run.colour);
      region.left = run.x;
      region.right = run.x + run.length - 1;
      region.top = region.bottom = run.y;
      region.first_run = r;
      regions.push_back(region);
    } else {
      region_index = region_of_root_[root];  // root < r: numbered already
    }
    Region& region = regions[region_index];
    region.left = std::min(region.left, int{run.x});
    region.right = std::max(region.right, run.x + run.length - 1);
    region.bottom = std::max(region.bottom, int{run.y});
    region.mass += run.length;
    // Sum of x over the run's pixels x0..x0+len-1, kept in centre_x until the end.
    region.centre_x += run.length * (run.x + 0.5 * (run.length - 1));
    region.centre_y += static_cast<double>(run.length) * run.y;
    region.perimeter += 2 * run.length + 2 - 2 * overlap_[r];
    ++region.num_runs;
    run.label = region_index;
  }
  for (Region& region : regions) {
    region.centre_x /= region.mass;
    region.centre_y /= region.mass;
    region.density = static_cast<double>(region.mass) / (region.width() * region.height());
  }
}

}  // namespace uchile::perception
