#include "mapping/network.hpp"

namespace umbra::mapping {
namespace {

Eigen::Vector2d scan_centre(const ScanPoints& s) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& p : s.points) c += p;
  return s.empty() ? c : Eigen::Vector2d(c / static_cast<double>(s.size()));
}

}  // namespace

std::size_t scan_bytes(const ScanPoints& scan) {
  return (scan.points.capacity() + scan.normals.capacity()) * sizeof(Eigen::Vector2d);
}

Network::Network(const std::vector<KeyFrame>& frames) {
  for (const auto& f : frames) append(f);
}

int Network::append(KeyFrame frame) {
  refs_.emplace_back();
  lru_at_.emplace_back();
  centres_.push_back(scan_centre(frame.scan));
  poses_.push_back(frame.odometry);
  travel_at_.push_back(0.0);
  frames_.push_back(std::move(frame));
  return size() - 1;
}

void Network::release_scan(int k) {
  release_reference(k);
  ScanPoints& s = frames_[static_cast<std::size_t>(k)].scan;
  if (s.points.capacity() == 0 && s.normals.capacity() == 0) return;
  ++scans_released_;
  scan_bytes_released_ += scan_bytes(s);
  s = ScanPoints{};  // move-assigned: the buffers go
}

const registration::ReferenceScan& Network::reference(int k) const {
  const auto at = static_cast<std::size_t>(k);
  auto& ref = refs_[at];
  if (ref) {
    lru_.splice(lru_.begin(), lru_, lru_at_[at]);
    return *ref;
  }
  ref = std::make_unique<registration::ReferenceScan>(frame(k).scan);
  ++references_built_;
  lru_.push_front(k);
  lru_at_[at] = lru_.begin();
  while (reference_cap_ > 0 && lru_.size() > reference_cap_) {
    refs_[static_cast<std::size_t>(lru_.back())].reset();
    lru_.pop_back();
  }
  return *ref;
}

void Network::release_reference(int k) {
  const auto at = static_cast<std::size_t>(k);
  if (!refs_[at]) return;
  lru_.erase(lru_at_[at]);
  refs_[at].reset();
}

void Network::add(const Link& link) {
  links_.push_back(link);
  linked_.insert({link.from, link.to});
}

void Network::remove_last() {
  if (links_.empty()) return;
  linked_.erase({links_.back().from, links_.back().to});
  links_.pop_back();
}

void Network::set_links(std::vector<Link> links) {
  links_ = std::move(links);
  linked_.clear();
  for (const auto& l : links_) linked_.insert({l.from, l.to});
}

bool Network::try_link(const registration::ReferenceScan& reference, int i, int k, const registration::IcpPrior& prior,
                       NetworkEdge::Kind kind, double min_inlier, const registration::IcpConfig& icp,
                       double covariance_scale) {
  const registration::IcpResult r = registration::align(reference, frame(k).scan, prior, icp);
  if (!r.trusted || r.inlier_ratio < min_inlier) return false;
  add({i, k, r.pose, covariance_scale * r.covariance, kind, claim(r, covariance_scale)});
  return true;
}

}  // namespace umbra::mapping
