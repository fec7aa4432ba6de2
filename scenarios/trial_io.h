// Writers for a trial's log: events.csv, samples.csv and trial.json. Numbers use the
// shortest form that round-trips, so identical runs give byte-identical files.
#pragma once

#include <iosfwd>

#include "scenarios/table.h"
#include "scenarios/trial.h"

namespace dyadsim::scenarios {

// The files' columns (the tables read the log, which must outlive them).
// Every column, its unit and its codes: docs/data.md.
Table events_table(const TrialLog& log);   // tick,time_s,kind,choice,handle,decision_type,from,to,cause
Table samples_table(const TrialLog& log);  // tick,time_s, the path at the cursor, then per handle h<N>_*

void write_events_csv(const TrialLog& log, std::ostream& os);   // one row per event
void write_samples_csv(const TrialLog& log, std::ostream& os);  // one row per tick
void write_trial_json(const TrialLog& log, const Scenario& sc, std::ostream& os);

}  // namespace dyadsim::scenarios
