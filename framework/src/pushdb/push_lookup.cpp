// Lookup in a push table (docs/pushdb.md, "Lookup" and "When the table is not trusted"): a query
// pose is answered from the grid rows around it, each row's stored trajectory moved by the offset
// between the row's contact pose and the query's, and the rows blended bilinearly. Where the rows
// around a query disagree, the answer carries a doubt and the caller asks the engine instead.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>

#include "clutterplan/collision/collision.hpp"
#include "clutterplan/core/error.hpp"
#include "clutterplan/pushdb/push_table.hpp"
#include "pushdb/refined_rows.hpp"
#include "pushdb/table_storage.hpp"
#include "pushdb/trajectory_codec.hpp"

namespace clutterplan {

using pushdb_detail::RowRecord;
using pushdb_detail::SampleRecord;
using pushdb_detail::Tail;

namespace {

// A query this close to (or inside) the contact pose counts as touching it [m]: the planner's
// start poses touch the target within the collision layer's tolerance (kContactTolerance, 1 µm),
// so a start that deep is touching, not overlapping.
constexpr double kTouchingTolerance = 2.0 * kContactTolerance;
// The blend is checked against the hand this much inside the promised limit, so that a pose
// measured by another kernel still meets kLookupPenetrationLimit [m].
constexpr double kPenetrationCheckMargin = 5e-5;
// Rows whose predictions differ by more than this many grid steps (in position, or in yaw
// modulo the footprint's symmetry) are not blended.
constexpr double kSpreadSteps = 2.0;
// Samples after the rows' last graspable travel searched for the blend's crossing.
constexpr int kGraspableSearchSamples = 3;

bool hasContact(const RowRecord& r) { return (r.flags & pushdb_detail::kRowContact) != 0; }

// The samples of block b of a row, decoded. A sample is decoded from its block's first, and
// lookups read the same few rows at many travels (a push, its trajectory, the search for the
// graspable travel), so each thread keeps the blocks it decoded last, keyed by the row's serial
// (its table's, or a refined row's own; never reused in a process) and the block's index. The
// pointer is valid until the thread's next call.
const SampleRecord* decodedBlock(const pushdb_detail::RowData& row, std::uint64_t b) {
  struct Entry {
    std::uint64_t serial = 0;  // 0: empty
    std::uint64_t block = 0;
    std::array<SampleRecord, pushdb_detail::kBlockSamples> samples{};
  };
  constexpr int kEntryBits = 8;
  thread_local std::array<Entry, std::size_t{1} << kEntryBits> cache;
  const RowRecord& r = *row.record;
  const std::uint64_t block = r.firstBlock + b;
  const std::uint64_t mixed = (block ^ (row.serial << 40)) * 0x9E3779B97F4A7C15ull;
  Entry& e = cache[static_cast<std::size_t>(mixed >> (64 - kEntryBits))];
  if (e.serial != row.serial || e.block != block) {
    const pushdb_detail::BlockRecord& record = row.blocks[block];
    const auto count = static_cast<std::uint32_t>(std::min<std::uint64_t>(
        pushdb_detail::kBlockSamples, r.sampleCount - b * pushdb_detail::kBlockSamples));
    pushdb_detail::decodeTrustedBlock(record, count, row.stream + record.streamOffset,
                                      e.samples.data());
    e.serial = row.serial;
    e.block = block;
  }
  return e.samples.data();
}

// Pose of a row's object after `travel` of hand travel from its contact pose, in the row's H0,
// as raw numbers (no trigonometry; the yaw is not wrapped).
SampleRecord rowSample(const pushdb_detail::RowData& row, double spacing, double travel) {
  constexpr std::uint32_t kBlock = pushdb_detail::kBlockSamples;
  const RowRecord& r = *row.record;
  const std::uint32_t last = r.sampleCount - 1;
  auto sample = [&](std::uint64_t i) -> SampleRecord {
    const std::uint64_t stored = std::min<std::uint64_t>(i, last);
    const SampleRecord s = decodedBlock(row, stored / kBlock)[stored % kBlock];
    if (i > last && static_cast<Tail>(r.tail) == Tail::kCarried) {
      return {s.x + static_cast<double>(i - last) * spacing, s.y, s.yaw};
    }
    return s;
  };
  const double t = std::max(0.0, travel / spacing);
  const double nearest = static_cast<double>(pushdb_detail::roundHalfAway(t));  // std::round
  if (std::abs(t - nearest) <= 1e-9 * std::max(1.0, t)) {
    return sample(static_cast<std::uint64_t>(nearest));
  }
  const auto i = static_cast<std::uint64_t>(std::floor(t));
  const double f = t - static_cast<double>(i);
  SampleRecord a{};
  SampleRecord b{};
  if (i + 1 <= last && (i + 1) % kBlock != 0) {  // both stored, in one block
    const SampleRecord* s = decodedBlock(row, i / kBlock);
    a = s[i % kBlock];
    b = s[i % kBlock + 1];
  } else {
    a = sample(i);
    b = sample(i + 1);
  }
  return {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), a.yaw + f * (b.yaw - a.yaw)};
}

// Bounds on rowSample(row, spacing, t) over every t in [from, to]: a box around its positions and
// the range of its yaws. Interpolation there reads the stored samples from floor(from) to
// ceil(to) (in samples), and past the last one its tail (carried on along x, or standing).
struct RowSampleBounds {
  Aabb box;
  double yawLo = std::numeric_limits<double>::infinity();
  double yawHi = -std::numeric_limits<double>::infinity();
  void add(double x, double y, double yaw) {
    box.extend(Aabb{Vec2(x, y), Vec2(x, y)});
    yawLo = std::min(yawLo, yaw);
    yawHi = std::max(yawHi, yaw);
  }
};
RowSampleBounds rowSampleBounds(const pushdb_detail::RowData& row, double spacing, double from,
                                double to) {
  constexpr std::uint32_t kBlock = pushdb_detail::kBlockSamples;
  const RowRecord& r = *row.record;
  const std::uint64_t last = r.sampleCount - 1;
  const auto first = static_cast<std::uint64_t>(std::floor(std::max(0.0, from / spacing)));
  const auto end = static_cast<std::uint64_t>(std::ceil(std::max(0.0, to / spacing)));
  RowSampleBounds out;
  const std::uint64_t stop = std::min(end, last);
  for (std::uint64_t i = first; i <= stop;) {
    const SampleRecord* block = decodedBlock(row, i / kBlock);
    const std::uint64_t blockEnd = std::min(stop, (i / kBlock + 1) * kBlock - 1);
    for (; i <= blockEnd; ++i) {
      const SampleRecord& sample = block[i % kBlock];
      out.add(sample.x, sample.y, sample.yaw);
    }
  }
  if (end > last) {
    const SampleRecord s = decodedBlock(row, last / kBlock)[last % kBlock];
    if (static_cast<Tail>(r.tail) == Tail::kCarried) {
      out.add(s.x + static_cast<double>(std::max(first, last + 1) - last) * spacing, s.y, s.yaw);
      out.add(s.x + static_cast<double>(end - last) * spacing, s.y, s.yaw);
    } else {
      out.add(s.x, s.y, s.yaw);
    }
  }
  return out;
}

// A box holding R(θ)·d for every θ in [lo, hi]: R(θ_mid)·d grown by half the arc's length, as no
// point of the arc is farther from its middle (one sine and cosine, where the arc's own box
// takes two); any direction (±|d|) for arcs of half a turn or more. The box of a shorter arc
// inside lies inside it (its middle is at most the difference of their half-lengths from this
// one's), so a run of stretches boxed at once holds the box of each (MoverSweep's probes), up
// to the rounding their slack covers.
Aabb turnedOffsetBounds(double dx, double dy, double lo, double hi) {
  // Far more than the rounding of the length, the sine and the cosine moves the box.
  constexpr double kRounding = 1e-12;
  const double r = std::sqrt(dx * dx + dy * dy) + kRounding;
  if (!(hi - lo < kPi)) return Aabb{Vec2(-r, -r), Vec2(r, r)};
  const double mid = 0.5 * (lo + hi);
  const double c = std::cos(mid);
  const double s = std::sin(mid);
  const Vec2 middle(c * dx - s * dy, s * dx + c * dy);
  const Vec2 grow = Vec2::Constant(0.5 * r * (hi - lo) + kRounding);
  return Aabb{middle - grow, middle + grow};
}

// Callers often prepare the same pose again (a push and then its trajectory): the contact
// interval, the costly part of a query, is remembered for each thread's last (table, y, yaw).
// The key identifies the inputs, hence the region.
std::optional<pushdb_detail::XInterval> cachedInterval(const pushdb_detail::ContactRegion& region,
                                                       const PushTableKey& key, double y,
                                                       double yaw) {
  struct Last {
    bool valid = false;
    std::uint64_t low = 0;
    std::uint64_t high = 0;
    std::uint64_t y = 0;
    std::uint64_t yaw = 0;
    std::optional<pushdb_detail::XInterval> interval;
  };
  thread_local Last last;
  const auto yBits = std::bit_cast<std::uint64_t>(y);
  const auto yawBits = std::bit_cast<std::uint64_t>(yaw);
  if (last.valid && last.low == key.low && last.high == key.high && last.y == yBits &&
      last.yaw == yawBits) {
    return last.interval;
  }
  last = {true, key.low, key.high, yBits, yawBits, region.at(y, yaw)};
  return last.interval;
}

// d mapped into [−σ/2, σ/2] (σ = the footprint's symmetry turn; 0 or 2π: the plain wrap).
double wrapSymmetric(double d, double symmetry) {
  d = wrapAngle(d);
  if (symmetry > 0.0 && symmetry < 2.0 * kPi - 1e-12) d -= symmetry * std::round(d / symmetry);
  return d;
}

}  // namespace

const char* toString(PushOutcome outcome) {
  switch (outcome) {
    case PushOutcome::kPushed:
      return "pushed";
    case PushOutcome::kUntouched:
      return "untouched";
    case PushOutcome::kOverlapping:
      return "overlapping";
    case PushOutcome::kBeyondTable:
      return "beyond table";
  }
  return "unknown";
}

const char* toString(PushLookupDoubt doubt) {
  switch (doubt) {
    case PushLookupDoubt::kNone:
      return "none";
    case PushLookupDoubt::kGraze:
      return "graze";
    case PushLookupDoubt::kContactPart:
      return "contact_part";
    case PushLookupDoubt::kOffset:
      return "offset";
    case PushLookupDoubt::kGraspability:
      return "graspability";
    case PushLookupDoubt::kSpread:
      return "spread";
    case PushLookupDoubt::kPenetration:
      return "penetration";
  }
  return "unknown";
}

const RowRecord* PushTable::rows() const { return storage_->rows; }
double PushTable::storedSpacing() const { return storage_->header.sampleSpacing; }

Pose2 PushTable::rowPose(int row, double travel) const {
  const SampleRecord s = rowSample(storedRow(row), storage_->header.sampleSpacing, travel);
  return Pose2(s.x, s.y, wrapAngle(s.yaw));
}

bool PushTable::penetratesHand(const Pose2& X_HO, double depth) const {
  const RoundedConvex object = objectOutline_.placed(X_HO);
  for (const RoundedConvex& part : handRegions_) {
    if (part.bounds().overlaps(object.bounds()) && overlapsDeeperThan(object, part, depth)) {
      return true;
    }
  }
  return false;
}

// -----------------------------------------------------------------------------------------------
// Preparing a query.

pushdb_detail::RowData PushTable::storedRow(int index) const {
  return {&storage_->rows[index], storage_->blocks,
          reinterpret_cast<const std::uint8_t*>(storage_->stream), storage_->serial};
}

pushdb_detail::RowData PushTable::rowAt(int level, int j, int k) const {
  // A point of even (j, k) is the point (j / 2, k / 2) of the level above.
  while (level > 0 && j % 2 == 0 && k % 2 == 0) {
    --level;
    j /= 2;
    k /= 2;
  }
  if (level == 0) return storedRow(rowIndex(j, k));
  return refined_->at(level, j, k);
}

std::size_t PushTable::refinedRowsMade() const { return refined_->made(); }
double PushTable::refinedRowSeconds() const { return refined_->seconds(); }

PushQuery PushTable::query(const Pose2& X_HO, PushLookupMethod method) const {
  return query(X_HO, method, 0);
}

PushQuery PushTable::query(const Pose2& X_HO, PushLookupMethod method, int level) const {
  if (!X_HO.isFinite()) throw InvalidArgument("push lookup: the start pose must be finite");
  if (level < 0 || level > kMaxRefinement) {
    throw InvalidArgument(fmt::format(
        "push lookup: the refinement level must be in [0, {}], got {}", kMaxRefinement, level));
  }
  PushQuery q;
  q.table_ = this;
  q.X_HO_ = X_HO;
  q.method_ = method;
  q.level_ = level;
  const double x = X_HO.x();
  const double y = X_HO.y();
  const double yaw = X_HO.yaw();
  // Graspable during free travel: the COM crosses the fingertip line at x − fingertipX.
  if (grasp_ && std::abs(y) < grasp_->halfOpening) {
    q.freeGraspable_ = std::max(0.0, x - grasp_->fingertipX);
  }
  std::optional<pushdb_detail::XInterval> iv;
  if (std::abs(y) <= maxHandY_) iv = cachedInterval(storage_->region, key_, y, yaw);
  if (!iv || x <= iv->lo) return q;  // never touched: it stays put
  if (x < iv->hi - kTouchingTolerance) {
    q.overlapping_ = true;
    return q;
  }
  q.freeTravel_ = std::max(0.0, x - iv->hi);
  q.pushedFrom_ = q.freeTravel_;

  // The grid of this level: the table's steps halved `level` times.
  const double scale = 1.0 / static_cast<double>(1 << level);
  const double yStep = yStep_ * scale;
  const double yawStep = yawStep_ * scale;
  const int yCount = (yCount_ - 1) * (1 << level) + 1;
  const int yawCount = yawCount_ * (1 << level);

  // The nearest row of a grid, and of this level's; nearestRow() is the table's at every level.
  auto nearestOf = [&](double ys, double yaws, int ny, int nyaw) {
    const int jj = std::clamp(static_cast<int>(std::lround((y - yMin_) / ys)), 0, ny - 1);
    int kk = static_cast<int>(std::lround(yaw / yaws)) % nyaw;
    if (kk < 0) kk += nyaw;
    return std::pair{jj, kk};
  };
  const auto [j, k] = nearestOf(yStep, yawStep, yCount, yawCount);
  if (level == 0) {
    q.row_ = rowIndex(j, k);
  } else {
    const auto [jTable, kTable] = nearestOf(yStep_, yawStep_, yCount_, yawCount_);
    q.row_ = rowIndex(jTable, kTable);
  }
  // The level's nearest row, and the four around the query (bilinear in y and yaw).
  const pushdb_detail::RowData nearest = rowAt(level, j, k);
  auto corner = [&](const pushdb_detail::RowData& r, int jj, int kk, double weight) {
    return PushQuery::Corner{r, kk * yawStep, iv->hi - r.record->contactX, y - (yMin_ + jj * yStep),
                             weight};
  };
  if (hasContact(*nearest.record)) q.nearest_ = corner(nearest, j, k, 1.0);

  const double fy = std::clamp((y - yMin_) / yStep, 0.0, static_cast<double>(yCount - 1));
  const int j0 = std::max(0, std::min(static_cast<int>(std::floor(fy)), yCount - 2));
  const double ty = fy - j0;
  const double fk = wrapAngle(yaw) / yawStep;
  const int k0 = static_cast<int>(std::floor(fk));
  const double tk = fk - k0;
  // A row may differ from the query's contact pose by a grid step in y and the change a yaw
  // step makes to the contact x of this object.
  const double offsetLimit = yStep + inputs_.object.boundingRadius() * yawStep + 1e-9;
  for (int a = 0; a < 2; ++a) {
    const int jj = std::min(j0 + a, yCount - 1);
    for (int b = 0; b < 2; ++b) {
      int kk = (k0 + b) % yawCount;
      if (kk < 0) kk += yawCount;
      const pushdb_detail::RowData row = rowAt(level, jj, kk);
      const RowRecord& r = *row.record;
      PushLookupDoubt doubt = PushLookupDoubt::kNone;
      if (!hasContact(r)) {
        doubt = PushLookupDoubt::kGraze;
      } else if (static_cast<int>(r.firstPart) != iv->hiPart + 1) {
        doubt = PushLookupDoubt::kContactPart;
      } else if (std::abs(iv->hi - r.contactX) > offsetLimit) {
        doubt = PushLookupDoubt::kOffset;
      }
      if (q.startDoubt_ == PushLookupDoubt::kNone) q.startDoubt_ = doubt;
      if (method != PushLookupMethod::kBilinearBodyOffset) continue;
      const double w = (a == 0 ? 1.0 - ty : ty) * (b == 0 ? 1.0 - tk : tk);
      if (w <= 0.0) continue;
      if (!hasContact(r)) {
        q.stillCorner_ = true;
        continue;
      }
      q.corners_[static_cast<std::size_t>(q.cornerCount_++)] = corner(row, jj, kk, w);
    }
  }
  if (!hasContact(*nearest.record)) {
    q.startDoubt_ = PushLookupDoubt::kGraze;
    q.rowless_ = q.cornerCount_ == 0;  // a graze no row sees: the pose stays put
  }
  return q;
}

// -----------------------------------------------------------------------------------------------
// Answers of a prepared query.

// The body-offset prediction from a row: X = P · δ with δ = G⁻¹·Q (G the row's contact pose, Q
// the query's), i.e. p_X = p_P + R(θ_P − θ_G)(p_Q − p_G), θ_X = θ_P + θ_Q − θ_G; then the free
// travel is added along x. One sine and cosine per row.
PushQuery::Raw PushQuery::fromCorner(const Corner& c, double contactTravel) const {
  const SampleRecord P = rowSample(c.row, table_->storedSpacing(), contactTravel);
  const double turn = P.yaw - c.yawK;
  const double cs = std::cos(turn);
  const double sn = std::sin(turn);
  return Raw{P.x + cs * c.dx - sn * c.dy + freeTravel_, P.y + sn * c.dx + cs * c.dy,
             turn + X_HO_.yaw()};
}

PlanarPose PushQuery::blendAt(double s, std::array<Raw, 4>* out) const {
  const double contactTravel = s - freeTravel_;
  if (rowless_) return PlanarPose::of(X_HO_);
  if (method_ == PushLookupMethod::kNearestHandOffset) {
    const SampleRecord P = rowSample(nearest_.row, table_->storedSpacing(), contactTravel);
    return {Vec2(P.x + freeTravel_ + nearest_.dx, P.y + nearest_.dy),
            wrapAngle(P.yaw + wrapAngle(X_HO_.yaw() - nearest_.yawK))};
  }
  if (cornerCount_ == 0) {
    const Raw X = fromCorner(nearest_, contactTravel);
    return {Vec2(X.x, X.y), wrapAngle(X.yaw)};
  }
  // Bilinear over the corners; yaws as offsets from the heaviest corner's, each taken modulo the
  // footprint's symmetry (a square turned flush at 0° and at 90° is the same square).
  std::array<Raw, 4> raw{};
  int heaviest = 0;
  for (int c = 0; c < cornerCount_; ++c) {
    raw[static_cast<std::size_t>(c)] =
        fromCorner(corners_[static_cast<std::size_t>(c)], contactTravel);
    if (corners_[static_cast<std::size_t>(c)].weight >
        corners_[static_cast<std::size_t>(heaviest)].weight) {
      heaviest = c;
    }
  }
  double wSum = 0.0;
  double px = 0.0;
  double py = 0.0;
  const double turnRef = raw[static_cast<std::size_t>(heaviest)].yaw;
  double dTurn = 0.0;
  for (int c = 0; c < cornerCount_; ++c) {
    const Corner& corner = corners_[static_cast<std::size_t>(c)];
    Raw X = raw[static_cast<std::size_t>(c)];
    X.yaw = turnRef + wrapSymmetric(X.yaw - turnRef, table_->symmetry_);
    if (out) (*out)[static_cast<std::size_t>(c)] = X;
    wSum += corner.weight;
    px += corner.weight * X.x;
    py += corner.weight * X.y;
    dTurn += corner.weight * (X.yaw - turnRef);
  }
  return {Vec2(px / wSum, py / wSum), wrapAngle(turnRef + dTurn / wSum)};
}

Pose2 PushQuery::poseAt(double s) const {
  if (rowless_ || !(s > pushedFrom_) || s > table_->inputs().grid.distance + 1e-12) return X_HO_;
  return blendAt(s, nullptr).pose();
}

PlanarPose PushQuery::planarPoseAt(double s) const {
  if (rowless_ || !(s > pushedFrom_) || s > table_->inputs().grid.distance + 1e-12) {
    return PlanarPose::of(X_HO_);
  }
  return blendAt(s, nullptr);
}

bool PushQuery::positionBounds(double from, double to, Aabb& out) const {
  out = Aabb{};
  const Vec2 start = X_HO_.translation();
  // planarPoseAt()'s cases: the start pose before contact, beyond the table and where no row
  // answers; the blend between.
  const double end = table_->inputs().grid.distance + 1e-12;
  if (rowless_ || !(to > pushedFrom_) || from > end) {
    out.extend(Aabb{start, start});
    return true;
  }
  if (!(from > pushedFrom_) || to > end) out.extend(Aabb{start, start});
  const double spacing = table_->storedSpacing();
  const double a = std::max(from, pushedFrom_) - freeTravel_;
  const double b = std::min(to, end) - freeTravel_;
  // fromCorner() moves a row's sample by its offset turned by the sample's turn from the row's
  // yaw, and by the free travel; a bilinear blend is a weighted mean of its corners, so it lies
  // in the box around theirs.
  auto addCorner = [&](const Corner& c) {
    const RowSampleBounds row = rowSampleBounds(c.row, spacing, a, b);
    const Aabb turned = turnedOffsetBounds(c.dx, c.dy, row.yawLo - c.yawK, row.yawHi - c.yawK);
    const Vec2 shift(freeTravel_, 0.0);
    out.extend(Aabb{row.box.min + turned.min + shift, row.box.max + turned.max + shift});
  };
  if (method_ == PushLookupMethod::kNearestHandOffset) {
    const Aabb box = rowSampleBounds(nearest_.row, spacing, a, b).box;
    const Vec2 shift(freeTravel_ + nearest_.dx, nearest_.dy);
    out.extend(Aabb{box.min + shift, box.max + shift});
  } else if (cornerCount_ == 0) {
    addCorner(nearest_);
  } else {
    for (int c = 0; c < cornerCount_; ++c) addCorner(corners_[static_cast<std::size_t>(c)]);
  }
  // The blend's own rounding, well below anything a broad phase resolves.
  constexpr double kRounding = 1e-9;
  out.min -= Vec2::Constant(kRounding);
  out.max += Vec2::Constant(kRounding);
  return true;
}

PushOutcome PushQuery::outcomeAt(double distance) const {
  if (overlapping_) return PushOutcome::kOverlapping;
  if (distance > table_->inputs().grid.distance + 1e-12) return PushOutcome::kBeyondTable;
  return distance > pushedFrom_ ? PushOutcome::kPushed : PushOutcome::kUntouched;
}

std::optional<double> PushQuery::graspableTravel(double maxTravel, PushLookupDoubt& doubt) const {
  doubt = PushLookupDoubt::kNone;
  const auto& grasp = table_->grasp_;
  if (!grasp || overlapping_) return std::nullopt;
  // Graspable before the hand reaches it: exact.
  if (freeGraspable_ && *freeGraspable_ <= std::min(pushedFrom_, maxTravel)) return freeGraspable_;
  if (rowless_ || !(maxTravel > pushedFrom_)) return std::nullopt;
  // The rows that make the pose, and where each becomes graspable.
  std::array<const Corner*, 4> used{};
  int count = 0;
  if (method_ == PushLookupMethod::kBilinearBodyOffset && cornerCount_ > 0) {
    for (int c = 0; c < cornerCount_; ++c)
      used[static_cast<std::size_t>(count++)] = &corners_[static_cast<std::size_t>(c)];
  } else {
    used[static_cast<std::size_t>(count++)] = &nearest_;
  }
  int graspable = 0;
  double first = std::numeric_limits<double>::infinity();
  double last = 0.0;
  for (int c = 0; c < count; ++c) {
    const double g = used[static_cast<std::size_t>(c)]->row.record->graspableTravel;
    if (g < 0.0 || freeTravel_ + g > maxTravel) continue;
    ++graspable;
    first = std::min(first, g);
    last = std::max(last, g);
  }
  if (graspable == 0) return std::nullopt;
  const RowRecord* nearestRow = nearest_.row.record;
  const double nearestTravel = nearestRow && nearestRow->graspableTravel >= 0.0 &&
                                       freeTravel_ + nearestRow->graspableTravel <= maxTravel
                                   ? freeTravel_ + nearestRow->graspableTravel
                                   : std::numeric_limits<double>::quiet_NaN();
  auto doubted = [&]() -> std::optional<double> {
    doubt = PushLookupDoubt::kGraspability;
    if (std::isnan(nearestTravel)) return std::nullopt;
    return nearestTravel;
  };
  // Rows that disagree on whether it becomes graspable at all: where the nearest row says it
  // does not, the answer is "not graspable" (a grasp may be missed, never wrongly accepted);
  // where it says it does, the engine must decide.
  if (graspable < count) {
    if (std::isnan(nearestTravel)) return std::nullopt;
    return doubted();
  }
  // The blend's own crossing, searched from just before the first row's to just after the
  // last's: the travel returned is where poseAt() is graspable.
  const double spacing = table_->storedSpacing();
  const long from = std::max(0L, static_cast<long>(std::floor(first / spacing)) - 1);
  const long to = static_cast<long>(std::ceil(last / spacing)) + kGraspableSearchSamples;
  double before = std::numeric_limits<double>::quiet_NaN();  // x − fingertipX of the last sample
  double beforeTravel = 0.0;
  for (long i = from; i <= to; ++i) {
    const double s = std::min(freeTravel_ + static_cast<double>(i) * spacing, maxTravel);
    const PlanarPose X = i == 0 ? PlanarPose::of(X_HO_) : blendAt(s, nullptr);
    const Vec2 com_H(X.p.x() - s, X.p.y());
    const double ahead = com_H.x() - grasp->fingertipX;
    if (grasp->contains(com_H)) {
      if (!std::isnan(before) && before >= 0.0 && ahead < 0.0) {
        return beforeTravel + (s - beforeTravel) * before / (before - ahead);
      }
      return s;
    }
    if (s >= maxTravel) break;
    before = ahead;
    beforeTravel = s;
  }
  return doubted();
}

PushLookupDoubt PushQuery::doubtAt(double distance) const {
  if (overlapping_ || !(distance > pushedFrom_)) return PushLookupDoubt::kNone;
  if (startDoubt_ != PushLookupDoubt::kNone) return startDoubt_;
  std::array<Raw, 4> raw{};
  const PlanarPose X = blendAt(distance, &raw);
  if (method_ == PushLookupMethod::kBilinearBodyOffset && cornerCount_ > 1) {
    // The limits are the table's grid's at every level: a refined query is trusted where its
    // rows agree as well as the table's must.
    const double positionLimit = kSpreadSteps * table_->yStep_;
    const double yawLimit = kSpreadSteps * table_->yawStep_;
    const bool judgeYaw = table_->symmetry_ > 0.0;
    const double meanTurn = X.yaw;
    for (int c = 0; c < cornerCount_; ++c) {
      const Raw& r = raw[static_cast<std::size_t>(c)];
      if (std::hypot(r.x - X.p.x(), r.y - X.p.y()) > positionLimit ||
          (judgeYaw && std::abs(wrapSymmetric(r.yaw - meanTurn, table_->symmetry_)) > yawLimit)) {
        return PushLookupDoubt::kSpread;
      }
    }
  }
  const Pose2 X_HO(X.p.x() - distance, X.p.y(), X.yaw);
  if (table_->penetratesHand(X_HO, kLookupPenetrationLimit - kPenetrationCheckMargin)) {
    return PushLookupDoubt::kPenetration;
  }
  return PushLookupDoubt::kNone;
}

bool PushQuery::boundable() const {
  return !overlapping_ && !rowless_ && method_ == PushLookupMethod::kBilinearBodyOffset &&
         (cornerCount_ > 0 || nearest_.row.record != nullptr);
}

PushQuery::RowGraspability PushQuery::rowGraspability(double maxTravel) const {
  RowGraspability out;
  if (!boundable()) return out;
  auto count = [&](const Corner& c) {
    ++out.rows;
    const double g = c.row.record->graspableTravel;
    if (g < 0.0 || freeTravel_ + g > maxTravel) return;
    ++out.graspable;
    out.lastTravel = std::max(out.lastTravel, freeTravel_ + g);
    out.firstTravel = std::min(out.firstTravel, freeTravel_ + g);
  };
  if (cornerCount_ == 0) {
    count(nearest_);
  } else {
    for (int c = 0; c < cornerCount_; ++c) count(corners_[static_cast<std::size_t>(c)]);
  }
  if (stillCorner_) ++out.rows;
  return out;
}

int PushQuery::planarBoundsAt(double travel, PlanarBoundPoses& out, bool withPose) const {
  int n = 0;
  if (withPose) out[static_cast<std::size_t>(n++)] = planarPoseAt(travel);
  if (!boundable() || !(travel > pushedFrom_) || travel > table_->inputs().grid.distance + 1e-12) {
    return n;
  }
  const double contactTravel = travel - freeTravel_;
  auto add = [&](const Corner& c) {
    const Raw X = fromCorner(c, contactTravel);
    out[static_cast<std::size_t>(n++)] = {Vec2(X.x, X.y), wrapAngle(X.yaw)};
  };
  if (cornerCount_ == 0) {
    add(nearest_);
  } else {
    for (int c = 0; c < cornerCount_; ++c) add(corners_[static_cast<std::size_t>(c)]);
  }
  if (stillCorner_) out[static_cast<std::size_t>(n++)] = PlanarPose::of(X_HO_);
  return n;
}

int PushQuery::boundsAt(double travel, BoundPoses& out) const {
  PlanarBoundPoses planar;
  const int n = planarBoundsAt(travel, planar, false);
  out[0] = poseAt(travel);
  for (int j = 0; j < n; ++j) {
    out[static_cast<std::size_t>(j + 1)] = planar[static_cast<std::size_t>(j)].pose();
  }
  return n + 1;
}

// -----------------------------------------------------------------------------------------------
// One-shot answers.

PushPrediction PushTable::predict(const Pose2& X_HO, double distance,
                                  PushLookupMethod method) const {
  if (!(std::isfinite(distance) && distance >= 0.0) || !X_HO.isFinite()) {
    throw InvalidArgument(
        fmt::format("push lookup: distance must be finite and >= 0, got {}", distance));
  }
  const PushQuery q = query(X_HO, method);
  PushPrediction p;
  p.X_H0O = X_HO;
  p.outcome = q.outcomeAt(distance);
  p.contactTravel = q.pushedFrom_;  // ∞ if never touched or overlapping
  if (p.outcome == PushOutcome::kOverlapping || p.outcome == PushOutcome::kBeyondTable) {
    return p;
  }
  p.row = q.row_;
  PushLookupDoubt graspDoubt = PushLookupDoubt::kNone;
  p.graspableTravel = q.graspableTravel(distance, graspDoubt);
  if (p.outcome == PushOutcome::kPushed) {
    p.X_H0O = q.poseAt(distance);
    p.doubt = q.startDoubt_ != PushLookupDoubt::kNone ? q.startDoubt_
              : graspDoubt != PushLookupDoubt::kNone  ? graspDoubt
                                                      : q.doubtAt(distance);
  }
  return p;
}

std::vector<PushSample> PushTable::trajectory(const Pose2& X_HO, double distance,
                                              PushLookupMethod method) const {
  if (!(std::isfinite(distance) && distance >= 0.0) || !X_HO.isFinite()) {
    throw InvalidArgument(
        fmt::format("push lookup: distance must be finite and >= 0, got {}", distance));
  }
  return query(X_HO, method).trajectory(distance);
}

std::vector<PushSample> PushQuery::trajectory(double distance) const {
  const double spacing = table_->inputs().grid.sampleSpacing;
  const auto n = static_cast<std::size_t>(std::floor(distance / spacing + 1e-9));
  std::vector<PushSample> out;
  out.reserve(n + 2);
  for (std::size_t i = 0; i <= n; ++i) {
    const double s = static_cast<double>(i) * spacing;
    out.push_back({s, poseAt(s)});
  }
  if (distance - static_cast<double>(n) * spacing > 1e-12)
    out.push_back({distance, poseAt(distance)});
  return out;
}

}  // namespace clutterplan
