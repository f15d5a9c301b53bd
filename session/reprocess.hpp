// Reducing a stored run again from its raw scans, with another calibration or correction fit.
#pragma once

#include <string>
#include <vector>

#include "db/reprocess.hpp"
#include "db/store.hpp"

namespace tl::session {

// The new reductions of a run, one per measurement point of the plan, in its order, not yet
// stored: the caller shows them beside plan.points[i].current and stores them (or not).
struct Reprocessing {
  db::ReprocessPlan plan;
  std::vector<db::ReductionRecord> reductions;
  // False when the calibration record holds C alone (no fit statistics): the calibration's own
  // uncertainty is then unknown and left out of u.
  bool calibration_has_statistics = false;
};

// Reads the plan in one snapshot and reduces every measurement point with the run's recorded
// reduction settings (its configuration_json "reduction" object; docs/database.md). `fits`
// empty: the run's own fits. Throws tl::InputError / tl::StorageError naming what is missing.
Reprocessing reprocess_run(db::Store& store, db::Id run_id, db::Id calibration_id,
                           const std::vector<db::Id>& fits, const std::string& note);

}  // namespace tl::session
