#include "collision/fcl_adapter.hpp"

namespace clutterplan::detail {
namespace {

std::shared_ptr<fcl::CollisionGeometryd> prism(const std::vector<Vec2>& polygon) {
  const int n = static_cast<int>(polygon.size());
  auto vertices = std::make_shared<std::vector<fcl::Vector3d>>();
  vertices->reserve(static_cast<std::size_t>(2 * n));
  for (const auto& p : polygon) vertices->emplace_back(p.x(), p.y(), -0.5 * kPrismHeight);
  for (const auto& p : polygon) vertices->emplace_back(p.x(), p.y(), 0.5 * kPrismHeight);
  // Faces as [count, i0, i1, ...], counter-clockwise seen from outside.
  auto faces = std::make_shared<std::vector<int>>();
  faces->push_back(n);  // top, normal +z
  for (int i = 0; i < n; ++i) faces->push_back(n + i);
  faces->push_back(n);  // bottom, normal −z
  for (int i = n - 1; i >= 0; --i) faces->push_back(i);
  for (int i = 0; i < n; ++i) {  // sides
    const int j = (i + 1) % n;
    faces->insert(faces->end(), {4, i, j, n + j, n + i});
  }
  return std::make_shared<fcl::Convexd>(vertices, n + 2, faces);
}

}  // namespace

std::shared_ptr<fcl::CollisionGeometryd> toFclGeometry(const Shape& shape) {
  if (const auto* box = shape.asBox()) {
    return std::make_shared<fcl::Boxd>(box->size().x(), box->size().y(), kPrismHeight);
  }
  if (const auto* circle = shape.asCircle()) {
    return std::make_shared<fcl::Cylinderd>(circle->radius(), kPrismHeight);
  }
  return prism(shape.vertices());
}

fcl::Transform3d toFclTransform(const Pose2& X_WS) {
  fcl::Transform3d transform = fcl::Transform3d::Identity();
  transform.translation() = fcl::Vector3d(X_WS.x(), X_WS.y(), 0.0);
  transform.linear() = Eigen::AngleAxisd(X_WS.yaw(), fcl::Vector3d::UnitZ()).toRotationMatrix();
  return transform;
}

}  // namespace clutterplan::detail
