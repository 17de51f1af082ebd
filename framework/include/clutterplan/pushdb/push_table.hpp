#pragma once
// Pre-computed push trajectories of one object pushed by one hand (paper, Section II-B), their
// binary file format and their lookup. See docs/pushdb.md.
//
// Parameterisation. For a straight push along the hand's +x, the first contact of an object at
// (x, y, yaw) in the hand frame H depends only on (y, yaw). The table is a grid over (y, yaw); each
// row holds the contact pose (x_c(y, yaw), y, yaw) — the object just touching the hand's front —
// and the trajectory simulated from it. A query pose farther ahead first travels freely for
// x − x_c (the hand moves, the object does not), then follows the stored trajectory; shorter
// pushes are prefixes of the long one.
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "clutterplan/collision/planar_convex.hpp"
#include "clutterplan/core/export.hpp"
#include "clutterplan/geometry/pose2.hpp"
#include "clutterplan/geometry/shape.hpp"
#include "clutterplan/mechanics/push_simulator.hpp"
#include "clutterplan/mechanics/scene_push.hpp"
#include "clutterplan/scene/hand.hpp"
#include "clutterplan/scene/scene.hpp"

namespace clutterplan {

/// Bumped whenever the mechanics engine or the way tables are filled changes results; part of the
/// cache key, so old files are never loaded after such a change. 3: steps in which the object
/// turns more than kMaxTurnPerStep are integrated in parts. 4: tables hold samples quantised to
/// 10 µm and 1e-4 rad, and their tails start where they reproduce the rest that closely.
inline constexpr std::uint32_t kPushEngineVersion = 4;
/// Version of the binary layout (header and records); see docs/pushdb.md. 2: rows record the
/// hand part of their first contact. 3: samples quantised and coded in blocks of residuals.
inline constexpr std::uint32_t kPushTableFormatVersion = 3;

/// The discretisation of the contact region and of the trajectories: the knob that trades
/// pre-computation time and file size against lookup error (docs/pushdb.md has the table).
struct CLUTTERPLAN_API PushGridSpec {
  double yStep = 0.005;         ///< grid step of the object's y in the hand frame [m] (paper: 5 mm)
  double yawStep = kPi / 18.0;  ///< grid step of yaw [rad] (paper: 10°); rounded so it divides 2π
  double distance = 0.5;        ///< length of the stored push [m] (paper: 0.5 m)
  double sampleSpacing = 1e-3;  ///< trajectory resolution in hand travel [m]; divides distance
  double simulationStep = 1e-3;  ///< integration step handed to the engine [m]

  /// Throws InvalidArgument (naming the value) unless every field is positive and finite, yawStep
  /// ≤ π, simulationStep ≤ sampleSpacing and distance is a whole multiple of sampleSpacing.
  void validate() const;
  /// Number of yaw rows: round(2π / yawStep).
  int yawCount() const;
  /// The yaw step actually used: 2π / yawCount().
  double effectiveYawStep() const;
};

/// Everything that determines a table's content.
struct CLUTTERPLAN_API PushTableInputs {
  Hand hand = Hand::pr2();      ///< the hand that pushes
  Shape object = Circle(0.03);  ///< the object's footprint, its frame at the COM
  /// The support pressure distribution, which sets the limit-surface radius.
  PressureDistribution pressure = PressureDistribution::kCenter;
  double friction = 0.6;  ///< hand–object μ
  PushGridSpec grid;      ///< the table's discretisation
};

/// XXH3-128 of the canonical byte encoding of every input that changes a table's content (shape
/// type and dimensions, hand parts and grasp region, pressure and its limit-surface radius, μ,
/// grid, engine and format versions, framework version) and a fingerprint of the engine: the end
/// poses of three short pushes of the object (so an engine change that was not recorded in
/// kPushEngineVersion still changes the key when it changes those pushes). The hand's preset
/// name is not part of it.
struct CLUTTERPLAN_API PushTableKey {
  std::uint64_t low = 0;    ///< low 64 bits of the hash
  std::uint64_t high = 0;   ///< high 64 bits of the hash
  std::string hex() const;  ///< 32 lower-case hex digits, high word first
  /// Both words equal.
  bool operator==(const PushTableKey&) const = default;
};

/// The key of a table for `inputs` (runs the engine's three fingerprint pushes).
CLUTTERPLAN_API PushTableKey pushTableKey(const PushTableInputs& inputs);
/// The canonical encoding that is hashed (exposed for tests and debugging).
CLUTTERPLAN_API std::string pushTableKeyBytes(const PushTableInputs& inputs);

/// How a query is answered from a grid row (docs/pushdb.md compares them).
enum class PushLookupMethod {
  /// Nearest row; the offset δ = G⁻¹·Q between the row's contact pose G and the query's contact
  /// pose Q is applied in the object's body frame: X(s) · δ. The default (the more accurate one).
  kNearestBodyOffset,
  /// Nearest row; the offset is applied in the hand frame: the trajectory is translated by
  /// Q − G and every yaw turned by the yaw difference about the object's COM.
  kNearestHandOffset,
  /// The four rows around the query, each predicting with its body offset, blended bilinearly
  /// in (y, yaw) (rows without contact are left out). About 4× the cost of kNearestBodyOffset.
  kBilinearBodyOffset,
};

/// What a push of a given length does to the object, as the table answers it.
enum class PushOutcome {
  kPushed,       ///< the hand reaches the object within the push (it may still not move much)
  kUntouched,    ///< the push ends before the hand reaches the object, or it never would
  kOverlapping,  ///< the query pose interpenetrates the hand (or hides in a gap of the hand)
  kBeyondTable,  ///< the push is longer than the stored one
};

/// The outcome's name: "pushed", "untouched", "overlapping" or "beyond table".
CLUTTERPLAN_API const char* toString(PushOutcome outcome);

/// Why a lookup's answer is not to be trusted, so that the caller asks the engine instead
/// (docs/pushdb.md, "When the table is not trusted"). kNone: the answer holds.
enum class PushLookupDoubt {
  kNone,
  kGraze,         ///< a grid row around the query never touches the object: a swept edge is near
  kContactPart,   ///< the rows around it first touch the object with different hand parts
  kOffset,        ///< the query's contact pose is more than a grid step from a row's
  kGraspability,  ///< the rows disagree on whether (or where) the object becomes graspable
  kSpread,        ///< the rows' predictions differ by more than a grid step (yaw modulo symmetry)
  kPenetration,   ///< the blended pose lies more than kLookupPenetrationLimit inside the hand
};
/// The doubt's name: "none", "graze", "contact_part", "offset", "graspability", "spread"
/// or "penetration".
CLUTTERPLAN_API const char* toString(PushLookupDoubt doubt);

/// A trusted lookup never places the object deeper than this inside a hand part [m].
inline constexpr double kLookupPenetrationLimit = 5e-4;

/// The answer of PushTable::predict() for one start pose and push length.
struct PushPrediction {
  PushOutcome outcome = PushOutcome::kUntouched;  ///< what the push does to the object
  Pose2 X_H0O;                 ///< predicted object pose in the hand's start frame after the push
  double contactTravel = 0.0;  ///< hand travel before first contact [m] (∞ if never)
  /// First travel at which the predicted pose (the same blend as X_H0O) is graspable.
  std::optional<double> graspableTravel;
  int row = -1;                                    ///< nearest grid row, −1 if none
  PushLookupDoubt doubt = PushLookupDoubt::kNone;  ///< kNone unless outcome is kPushed
};

class PushTable;
namespace pushdb_detail {
struct RowRecord;
struct BlockRecord;
class RefinedRows;
/// What a lookup reads of one grid row (private to pushdb): its record and where its coded
/// samples are; `serial` keys the lookups' decoded-block cache (one per table for its stored
/// rows, one per refined row).
struct RowData {
  const RowRecord* record = nullptr;
  const BlockRecord* blocks = nullptr;  ///< block b of the row is blocks[record->firstBlock + b]
  const std::uint8_t* stream = nullptr;
  std::uint64_t serial = 0;
};
}  // namespace pushdb_detail

/// One start pose prepared for lookups at many travels: its contact interval, the grid rows
/// around it and their offsets are worked out once. Poses at every travel are the same numbers
/// PushTable::predict gives. Holds a pointer to its table (which must outlive it).
class CLUTTERPLAN_API PushQuery final : public PushPoseSource {
 public:
  /// Pose in H0 after `travel` of hand travel.
  Pose2 poseAt(double travel) const override;
  /// poseAt()'s numbers without its trigonometry.
  PlanarPose planarPoseAt(double travel) const override;
  /// poseAt() at 0, every sample spacing and `distance` (PushTable::trajectory's samples).
  std::vector<PushSample> trajectory(double distance) const;
  /// The outcome of a push of `distance` (kPushed once the hand reaches the object).
  PushOutcome outcomeAt(double distance) const;
  double contactTravel() const { return pushedFrom_; }  ///< hand travel to first contact [m], or ∞
  /// First travel ≤ maxTravel at which poseAt() is graspable, with a doubt (kGraspability) when
  /// the rows disagree on it or the blend does not become graspable where they do.
  std::optional<double> graspableTravel(double maxTravel, PushLookupDoubt& doubt) const;
  /// Doubts about the pose at `distance`: those of the start pose (graze, contact part, offset),
  /// then the rows' spread and the blend's penetration of the hand there.
  PushLookupDoubt doubtAt(double distance) const;
  /// The blend and each row it blends, on its own, at `travel` (with the start pose where a row
  /// around the query has no contact): where the rows disagree, the object is taken to be within
  /// the hull of these footprints.
  int boundsAt(double travel, BoundPoses& out) const override;
  /// boundsAt()'s numbers without their trigonometry (less poseAt()'s unless `withPose`).
  int planarBoundsAt(double travel, PlanarBoundPoses& out, bool withPose) const override;
  /// A box holding planarPoseAt()'s positions over [from, to]: the blended rows' stored samples
  /// there (no blend), each moved by its offset turned through the samples' yaws (docs/pushdb.md).
  bool positionBounds(double from, double to, Aabb& out) const override;
  /// Of the rows boundsAt() names (a row without contact counting as one that never makes it
  /// graspable): how many become graspable within maxTravel, and the latest travel at which one
  /// does. A bound is graspable only where every row is, and "never graspable" is trusted
  /// only where no row is.
  struct RowGraspability {
    int rows = 0;             ///< rows counted
    int graspable = 0;        ///< of them, those graspable within maxTravel
    double lastTravel = 0.0;  ///< the latest travel at which one becomes graspable [m]
    /// The earliest travel at which one becomes graspable [m] (∞ if none does).
    double firstTravel = std::numeric_limits<double>::infinity();
  };
  /// Counts the rows of boundsAt() that become graspable within maxTravel; all zero unless
  /// boundable().
  RowGraspability rowGraspability(double maxTravel) const;
  /// True if boundsAt() names the rows that make the answer: the query touches a row and is
  /// answered by the bilinear blend.
  bool boundable() const;
  /// Index of the nearest grid row (PushTable::rowIndex), −1 if the hand never touches the
  /// object or overlaps it.
  int nearestRow() const { return row_; }
  /// The refinement level its rows come from (PushTable::query).
  int level() const { return level_; }

 private:
  friend class PushTable;
  struct Corner {
    pushdb_detail::RowData row;
    double yawK = 0.0;  ///< the row's yaw
    double dx = 0.0;    ///< query contact pose minus the row's, in the hand frame
    double dy = 0.0;
    double weight = 1.0;
  };
  struct Raw {
    double x, y, yaw;
  };
  Raw fromCorner(const Corner& corner, double contactTravel) const;
  PlanarPose blendAt(double travel, std::array<Raw, 4>* corners) const;

  const PushTable* table_ = nullptr;
  Pose2 X_HO_;
  PushLookupMethod method_ = PushLookupMethod::kBilinearBodyOffset;
  bool overlapping_ = false;
  bool rowless_ = false;  ///< touched, but no row around it is: the pose stays put (and is doubted)
  double freeTravel_ = 0.0;
  double pushedFrom_ = std::numeric_limits<double>::infinity();
  std::optional<double> freeGraspable_;
  std::array<Corner, 4> corners_{};
  int cornerCount_ = 0;       ///< bilinear corners with contact and weight > 0
  bool stillCorner_ = false;  ///< a bilinear corner with weight > 0 has no contact
  Corner nearest_;
  int row_ = -1;
  int level_ = 0;  ///< the refinement level whose grid the corners come from
  PushLookupDoubt startDoubt_ = PushLookupDoubt::kNone;
};

/// Progress of a build: rows done of rows total (called from worker threads, serialised).
using PushBuildProgress = std::function<void(std::size_t done, std::size_t total)>;

/// How PushTable::build() runs: threads, progress reports and an early stop.
struct PushBuildOptions {
  int threads = 1;             ///< ≥ 1; the result does not depend on it
  PushBuildProgress progress;  ///< optional
  /// Optional termination condition, polled before each row (from worker threads); once it
  /// returns true the build stops promptly and returns no table.
  std::function<bool()> shouldStop;
};

/// One object's table. Its stored rows are immutable after construction; the rows between them
/// that refined queries read are simulated once, when first read, and kept with the table. Every
/// const method is thread-safe, and allocation-free unless it returns a vector or makes a
/// refined row.
class CLUTTERPLAN_API PushTable {
 public:
  ~PushTable();
  PushTable(const PushTable&) = delete;
  PushTable& operator=(const PushTable&) = delete;

  /// Simulates every row of the grid. Throws InvalidArgument for invalid inputs; returns nullptr
  /// if options.shouldStop fired.
  static std::shared_ptr<const PushTable> build(const PushTableInputs& inputs,
                                                const PushBuildOptions& options = {});

  /// Why a file could not be used.
  enum class LoadProblem {
    kNone,
    kMissing,    ///< no such file
    kIoError,    ///< it exists but cannot be read or mapped
    kTruncated,  ///< shorter than its header or than the header says
    kNotATable,  ///< wrong magic: some other file
    kWrongEndianness,
    kWrongVersion,    ///< another format or engine version
    kCorruptHeader,   ///< header checksum mismatch or inconsistent sizes
    kKeyMismatch,     ///< a table for other inputs
    kCorruptPayload,  ///< payload checksum mismatch or inconsistent records
  };
  /// What load() found: the table, or why the file could not be used.
  struct LoadResult {
    std::shared_ptr<const PushTable> table;       ///< set iff problem == kNone
    LoadProblem problem = LoadProblem::kMissing;  ///< kNone for a usable file
    std::string message;                          ///< one sentence naming the file and the problem
  };
  /// Maps and validates a file for these inputs; never throws for a bad file.
  static LoadResult load(const std::filesystem::path& file, const PushTableInputs& inputs);

  /// Writes the table atomically (temporary file, fsync, rename). Throws std::system_error.
  void save(const std::filesystem::path& file) const;
  /// The file image: header and payload, identical to what save() writes.
  std::span<const std::byte> bytes() const;

  /// A start pose prepared for lookups at many travels, from the table's own rows.
  PushQuery query(const Pose2& X_HO,
                  PushLookupMethod method = PushLookupMethod::kBilinearBodyOffset) const;
  /// The same from refinement level `level`'s grid (0 to kMaxRefinement; 0 is the table's own).
  /// Throws InvalidArgument for a level out of that range.
  PushQuery query(const Pose2& X_HO, PushLookupMethod method, int level) const;
  /// The deepest refinement level a query may ask for: level L answers from the grid with the
  /// table's steps halved L times, whose rows between the stored ones are simulated when first
  /// read and kept with the table (docs/pushdb.md, "Refined rows").
  static constexpr int kMaxRefinement = 3;
  /// Rows between the stored ones simulated so far, every level.
  std::size_t refinedRowsMade() const;
  /// The time the simulations of refinedRowsMade() took, summed over threads [s].
  double refinedRowSeconds() const;
  /// Refined rows held: simulated, or read with loadRefinedRows().
  std::size_t refinedRowsHeld() const;
  /// Writes every refined row held to `file` (a refined-rows file, docs/pushdb.md), atomically.
  /// Throws std::system_error.
  void saveRefinedRows(const std::filesystem::path& file) const;
  /// Reads a refined-rows file into the table. nullopt when its rows were taken or there is no
  /// such file; else one sentence naming the file and why none was taken (not one, for another
  /// table, truncated, corrupt, over kMaxRefinedFileBytes). Never throws for a bad file. A row's
  /// samples are decoded when a lookup first needs it: one that does not decode is simulated
  /// instead (one warning naming the file; it counts in refinedRowsMade(), so a database writes
  /// the file again). Not concurrent with lookups.
  std::optional<std::string> loadRefinedRows(const std::filesystem::path& file) const;
  /// The largest refined-rows file read [bytes].
  static constexpr std::uintmax_t kMaxRefinedFileBytes = std::uintmax_t{256} << 20;
  /// Predicted pose after the hand travels `distance` from the start, with the object at X_HO,
  /// with its graspable travel and its doubt.
  PushPrediction predict(const Pose2& X_HO, double distance,
                         PushLookupMethod method = PushLookupMethod::kBilinearBodyOffset) const;
  /// The predicted trajectory: the start, every sampleSpacing of hand travel, and `distance`.
  std::vector<PushSample> trajectory(
      const Pose2& X_HO, double distance,
      PushLookupMethod method = PushLookupMethod::kBilinearBodyOffset) const;

  /// The exact contact x for an object at height y with this yaw (the largest x at which it
  /// touches the hand), nullopt if a push along +x never touches it.
  std::optional<double> contactX(double y, double yaw) const;

  /// The inputs the table was built for.
  const PushTableInputs& inputs() const { return inputs_; }
  /// The key of those inputs (pushTableKey()).
  const PushTableKey& key() const { return key_; }
  /// Number of grid values of y, symmetric about 0.
  int yCount() const { return yCount_; }
  /// Number of grid values of yaw (PushGridSpec::yawCount()).
  int yawCount() const { return yawCount_; }
  /// The object's y in the hand frame at grid index j [m].
  double y(int j) const { return yMin_ + j * yStep_; }
  /// The object's yaw at grid index k [rad].
  double yaw(int k) const { return k * yawStep_; }
  /// Index of row (j, k): j-major, as storedSamples() and PushPrediction::row count rows.
  int rowIndex(int j, int k) const { return j * yawCount_ + k; }
  /// The contact pose of row (j, k), nullopt if the push never touches the object there.
  std::optional<Pose2> contactPose(int j, int k) const;
  /// Stored samples of a row (up to where its tail rule takes over; see docs/pushdb.md).
  std::size_t storedSamples(int row) const;
  /// Number of rows whose push touches the object.
  std::size_t rowsInContact() const;

  /// The memory behind a table (its file image, owned or mapped); opaque, defined privately.
  struct Storage;

 private:
  friend class PushQuery;
  PushTable(const PushTableInputs& inputs, std::unique_ptr<Storage> storage);
  Pose2 rowPose(int row, double travel) const;
  const pushdb_detail::RowRecord* rows() const;
  pushdb_detail::RowData storedRow(int index) const;
  /// Row (j, k) of refinement level `level`'s grid: stored, or simulated on first use.
  pushdb_detail::RowData rowAt(int level, int j, int k) const;
  const Storage& storage() const { return *storage_; }
  double storedSpacing() const;
  /// True if the object at X_HO (hand frame at the current travel) is deeper than `depth`
  /// inside some hand part.
  bool penetratesHand(const Pose2& X_HO, double depth) const;

  PushTableInputs inputs_;
  PushTableKey key_;
  std::unique_ptr<Storage> storage_;
  int yCount_ = 0;
  int yawCount_ = 0;
  double yMin_ = 0.0;
  double yStep_ = 0.0;
  double yawStep_ = 0.0;
  double maxHandY_ = 0.0;  ///< |y| beyond which nothing is touched
  std::optional<GraspRegion> grasp_;
  double symmetry_ = 2.0 * kPi;  ///< the object's rotational symmetry (Shape::rotationalSymmetry)
  std::vector<RoundedConvex> handRegions_;  ///< the hand's parts in H, for penetration checks
  ShapeOutline objectOutline_;
  std::unique_ptr<pushdb_detail::RefinedRows> refined_;  ///< its rows are made lazily (mutable)
};

/// The problem as LoadResult::message words it ("push table 'FILE' is …"): "valid",
/// "missing", "unreadable", "truncated", …
CLUTTERPLAN_API const char* toString(PushTable::LoadProblem problem);

/// The x-interval [rear, contact] of object poses (x, y, yaw) in the hand frame that touch or
/// overlap the hand: `contact` is where a push along +x first touches it (the contact pose of its
/// grid row), at or below `rear` a push never touches it. nullopt: never touched at this (y, yaw).
/// Exact for boxes, discs and convex polygons. A convenience that prepares the outlines per call;
/// PushTable::contactX is the fast path.
struct PushContactInterval {
  double rear;     ///< x at or below which a push never touches the object [m]
  double contact;  ///< x of the contact pose, where a push first touches it [m]
};
/// The contact interval of `object` at (y, yaw) in front of `hand`; see PushContactInterval.
CLUTTERPLAN_API std::optional<PushContactInterval> pushContactInterval(const Hand& hand,
                                                                       const Shape& object,
                                                                       double y, double yaw);

}  // namespace clutterplan
