// Sweep outputs beyond one run: joining the outputs of `hatp sweep --shard K/N` runs into exactly
// the unsharded output (`hatp sweep --merge`), and Table 1 of several sweeps side by side as
// Markdown or LaTeX (`hatp sweep a.hatp b.hatp --format markdown|latex`).
#pragma once

#include <hatp/hatp.hpp>

#include <string>
#include <vector>

namespace hatp::cli {

// Reads the shards' outputs (all TSV, or all JSON: told apart by their first character), checks
// that they come from the same sweep and do not overlap, and prints the merged output: TSV from
// TSV; from JSON, `format` (json, table, tsv, markdown or latex) with the summary recomputed over
// every row. Returns the exit code.
int merge_sweep_outputs(const std::vector<std::string>& files, const std::string& format,
                        const SweepRenderOptions& options);

struct ComparedSweep {
    std::string domain;  // the column heading is `domain sweep` (`cooking paper`)
    std::string sweep;
    std::vector<SweepModelFigures> figures;
};

// One column per sweep and belief model, one line per figure (S, each failure kind, Com, HWait,
// and under the 2023 rules Delayed and NonRelDiv), percentages truncated to `decimals` digits.
std::string markdown_table(const std::vector<ComparedSweep>& sweeps, unsigned decimals);
std::string latex_table(const std::vector<ComparedSweep>& sweeps, unsigned decimals);

} // namespace hatp::cli
