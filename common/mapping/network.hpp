#pragma once
// The constraint network of Yang et al. 2011, section 3.4, while it is being built:
// the map frames' current pose estimates, their scans ready for registration, and the
// relative-pose constraints between them (registration links and odometry). The front
// end (front_end.hpp) and the loop closer (loop_closer.hpp) add to it; the map builder
// (map_builder.hpp) solves it.
#include <Eigen/Core>
#include <algorithm>
#include <list>
#include <memory>
#include <set>
#include <utility>
#include <vector>

#include "core/pose2.hpp"
#include "mapping/keyframes.hpp"
#include "registration/icp.hpp"

namespace umbra::mapping {

/// An edge of the network, for pictures and reports.
struct NetworkEdge {
  int from = 0, to = 0;
  enum class Kind { kSequential, kOdometry, kLoop, kDense, kGps } kind = Kind::kSequential;
};

/// Pose of frame `to` in frame `from`, with its covariance.
struct Link {
  int from = 0, to = 0;
  Pose2 measurement;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  NetworkEdge::Kind kind = NetworkEdge::Kind::kSequential;
  /// What the map claims about the link (claim()): wider than `covariance` along a
  /// direction the scan pair hardly constrains. Only the frames' covariances use it
  /// (covariance_calibration.hpp); zero: the same as `covariance`.
  Eigen::Matrix3d claim_covariance = Eigen::Matrix3d::Zero();
};

/// A match's claim for Link::claim_covariance: its covariance times `covariance_scale`
/// (as the link's) plus what the claim probe added, which is absolute (the slide the
/// prediction allows) and takes no scale.
inline Eigen::Matrix3d claim(const registration::IcpResult& r, double covariance_scale) {
  return covariance_scale * r.covariance + (r.claim_covariance - r.covariance);
}

struct ConstraintCounts {
  std::size_t tried = 0;
  std::size_t kept = 0;
};

class Network {
 public:
  Network() = default;
  /// A network of copies of `frames` (as if each were appended).
  explicit Network(const std::vector<KeyFrame>& frames);
  /// Adds the next frame (its pose estimate: its odometry); returns its index.
  int append(KeyFrame frame);

  const std::vector<KeyFrame>& frames() const { return frames_; }
  const KeyFrame& frame(int k) const { return frames_[static_cast<std::size_t>(k)]; }
  int size() const { return static_cast<int>(frames_.size()); }
  /// Frame k's scan ready for registration, built on first use (a reference holds a
  /// copy of the scan and its kd-tree, about 1.8x the scan: frames that are never a
  /// reference never build one). At most reference_cap() are held: the least recently
  /// used goes first and is built again when it is needed (the same reference: the
  /// results do not depend on the cap). The reference returned stays valid until the
  /// next call of reference() for another frame.
  const registration::ReferenceScan& reference(int k) const;
  /// Frees frame k's reference once no registration will use it again.
  void release_reference(int k);
  static constexpr std::size_t kDefaultReferenceCap = 512;
  /// 0: no cap. At least 2.
  void set_reference_cap(std::size_t cap) { reference_cap_ = cap == 0 ? 0 : std::max<std::size_t>(cap, 2); }
  std::size_t reference_cap() const { return reference_cap_; }
  /// References held now, and built so far (a reference built again counts again).
  std::size_t references_held() const { return lru_.size(); }
  std::size_t references_built() const { return references_built_; }
  /// Frees frame k's scan and reference for good (its pose, links and scan centre stay):
  /// for frames no registration will use again.
  void release_scan(int k);
  /// Frames whose scans release_scan freed, and the bytes their points and normals held.
  std::size_t scans_released() const { return scans_released_; }
  std::size_t scan_bytes_released() const { return scan_bytes_released_; }
  /// Moves frame k out (its scan with it): the last use of the network's frames.
  KeyFrame take_frame(int k) { return std::move(frames_[static_cast<std::size_t>(k)]); }
  const std::vector<Eigen::Vector2d>& scan_centres() const { return centres_; }

  std::vector<Pose2>& poses() { return poses_; }
  const std::vector<Pose2>& poses() const { return poses_; }
  Pose2& pose(int k) { return poses_[static_cast<std::size_t>(k)]; }
  const Pose2& pose(int k) const { return poses_[static_cast<std::size_t>(k)]; }
  /// Path length from the first frame to frame k along the estimate.
  double travel(int k) const { return travel_at_[static_cast<std::size_t>(k)]; }
  void set_travel(int k, double metres) { travel_at_[static_cast<std::size_t>(k)] = metres; }
  const std::vector<double>& travels() const { return travel_at_; }

  std::vector<Link>& links() { return links_; }
  const std::vector<Link>& links() const { return links_; }
  void add(const Link& link);
  void remove_last();
  bool linked(int from, int to) const { return linked_.count({from, to}) > 0; }
  /// Replaces the links (after pruning); the linked pairs follow.
  void set_links(std::vector<Link> links);
  /// Removes the links from index `first` on for which drop(link) is true; returns them.
  template <typename Drop>
  std::vector<Link> remove_links_from(std::size_t first, Drop drop) {
    std::vector<Link> removed;
    std::size_t out = first;
    for (std::size_t i = first; i < links_.size(); ++i) {
      if (drop(links_[i])) {
        linked_.erase({links_[i].from, links_[i].to});
        removed.push_back(links_[i]);
      } else {
        links_[out++] = links_[i];
      }
    }
    links_.resize(out);
    return removed;
  }

  /// Registers frame k against `reference` (in frame i's coordinates) and adds the link
  /// when ICP trusts the match and it explains min_inlier of the scan.
  bool try_link(const registration::ReferenceScan& reference, int i, int k, const registration::IcpPrior& prior,
                NetworkEdge::Kind kind, double min_inlier, const registration::IcpConfig& icp,
                double covariance_scale);

 private:
  std::vector<KeyFrame> frames_;
  mutable std::vector<std::unique_ptr<registration::ReferenceScan>> refs_;
  mutable std::list<int> lru_;  // frames holding a reference, most recently used first
  mutable std::vector<std::list<int>::iterator> lru_at_;  // per frame: its place in lru_ (when it holds one)
  mutable std::size_t references_built_ = 0;
  std::size_t reference_cap_ = kDefaultReferenceCap;
  std::vector<Eigen::Vector2d> centres_;
  std::vector<Pose2> poses_;
  std::vector<double> travel_at_;
  std::vector<Link> links_;
  std::set<std::pair<int, int>> linked_;
  std::size_t scans_released_ = 0, scan_bytes_released_ = 0;
};

/// Bytes a scan's points and normals hold (their capacity).
std::size_t scan_bytes(const ScanPoints& scan);

}  // namespace umbra::mapping
