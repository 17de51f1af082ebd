#pragma once
// One grid row of a push table simulated and coded: what PushTable::build does for every row
// and RefinedRows for the rows between them. Private to pushdb.
#include "clutterplan/mechanics/push_simulator.hpp"
#include "clutterplan/pushdb/push_table.hpp"
#include "pushdb/contact_region.hpp"
#include "pushdb/table_format.hpp"
#include "pushdb/trajectory_codec.hpp"

namespace clutterplan::pushdb_detail {

/// A row's record and coded samples (RowRecord::firstBlock 0: its blocks are `coded.blocks`).
struct BuiltRow {
  RowRecord record{};
  CodedRow coded;
};

/// The row of a table with `inputs` whose object starts touching the hand at (y, yaw), simulated
/// as PushTable::build does (a record with no contact if the push never touches it there).
BuiltRow simulateRow(PushSimulator& simulator, const ContactRegion& region,
                     const PushTableInputs& inputs, double y, double yaw);

}  // namespace clutterplan::pushdb_detail
