#include "segment_search.hpp"

#include <algorithm>
#include <stdexcept>

#include "facet_tree.hpp"
#include "surface.hpp"

namespace impact::broadphase {

struct SegmentSearch::Impl {
  Surface surface;                    // facet k: a, b, a + N, b + N
  std::vector<Eigen::Vector3d> both;  // x0 then x1
  std::unique_ptr<FacetTree> tree;
};

namespace {
constexpr double kRebuildRatio = 4.0;
}

SegmentSearch::SegmentSearch(std::vector<std::array<int, 2>> segments, int points)
    : segments_(std::move(segments)), points_(points), impl_(std::make_unique<Impl>()) {
  if (segments_.empty()) throw std::invalid_argument("SegmentSearch: no segments");
  for (const auto& s : segments_)
    if (s[0] < 0 || s[1] < 0 || s[0] >= points || s[1] >= points || s[0] == s[1])
      throw std::invalid_argument("SegmentSearch: a segment's ends must be two points in range");
  for (const auto& s : segments_)
    impl_->surface.facets.push_back({s[0], s[1], s[0] + points, s[1] + points});
  impl_->both.resize(2 * static_cast<std::size_t>(points));
}

SegmentSearch::~SegmentSearch() = default;
SegmentSearch::SegmentSearch(SegmentSearch&&) noexcept = default;
SegmentSearch& SegmentSearch::operator=(SegmentSearch&&) noexcept = default;

void SegmentSearch::update(std::span<const Eigen::Vector3d> x0,
                           std::span<const Eigen::Vector3d> x1) {
  if (x0.size() != static_cast<std::size_t>(points_) || x1.size() != x0.size())
    throw std::invalid_argument("SegmentSearch::update: wrong number of points");
  std::copy(x0.begin(), x0.end(), impl_->both.begin());
  std::copy(x1.begin(), x1.end(), impl_->both.begin() + points_);
  if (!impl_->tree)
    impl_->tree = std::make_unique<FacetTree>(impl_->surface, impl_->both, kRebuildRatio);
  else
    impl_->tree->refit(impl_->both);
}

const Box& SegmentSearch::swept_box(int k) const {
  if (!impl_->tree) throw std::logic_error("SegmentSearch: query before the first update");
  return impl_->tree->facet_box(k);
}

void SegmentSearch::query(const Box& q, std::vector<int>& stack, std::vector<int>& hits) const {
  if (!impl_->tree) throw std::logic_error("SegmentSearch: query before the first update");
  const std::size_t first = hits.size();
  impl_->tree->query(q, stack, hits);
  std::sort(hits.begin() + static_cast<std::ptrdiff_t>(first), hits.end());
}

}  // namespace impact::broadphase
