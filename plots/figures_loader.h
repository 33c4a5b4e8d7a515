// WriteAllFigures through the figures plugin (plots/figures_plugin.h), loaded on first use.
//
// The plugin is $ADSBTRACK_FIGURES_PLUGIN when that is set (and then only that); otherwise
// ../lib/libadsbtrack_figures.so from the executable's directory (the build tree: build/bin
// and build/lib), then the executable's own directory. Not found, or the symbol missing, is
// an error that names every place tried; bad input inside the plugin comes back as
// InputError (exit status 2), anything else as std::runtime_error.
#pragma once

#include <string>
#include <vector>

#include "core/io/json.h"

namespace adsbtrack {

// `results_text`: results.json (or study.json) as read, so that the lines of messages are
// the file's; the plugin keeps of it only what the figures read (ResultsFiguresKeep).
std::vector<std::string> WriteAllFiguresFromTextWithPlugin(const std::string& results_text,
                                                           const std::string& results_dir,
                                                           const std::string& out_dir,
                                                           const std::string& results_name);
// The same from a document (its Dump, which has the lines of the file Dump writes).
std::vector<std::string> WriteAllFiguresWithPlugin(const Json& results,
                                                   const std::string& results_dir,
                                                   const std::string& out_dir,
                                                   const std::string& results_name);

// plots/estimate_figures.h through the plugin; `request` as figures_plugin.h's
// adsbtrack_write_estimate_figures_v2 reads it; *left_out_count receives the number of
// aircraft max_tracks left out and *left_out "ICAO24 (N rows)" for the longest of them.
// Errors as above.
std::vector<std::string> WriteEstimateFiguresWithPlugin(const Json& request,
                                                        std::vector<std::string>* left_out,
                                                        size_t* left_out_count);

}  // namespace adsbtrack
