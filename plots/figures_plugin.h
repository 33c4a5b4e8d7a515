// The C interface of the figures plugin, libadsbtrack_figures.so (figures_plugin.cc).
//
// The figures need OpenCV's imgcodecs, whose Debian build pulls in ~140 shared libraries
// (GDAL, DICOM, HEIF, ...): loading them costs 0.12 s at every start of the executable,
// a fifth of `adsbtrack filter` on a 10^5-row file. So the executable does not link OpenCV;
// `plot` and `bench` dlopen this module when they draw (plots/figures_loader.h).
//
// The interface is C (no C++ types or exceptions cross the boundary) and versioned by the
// symbol name: a change of the signature is a new symbol.
#pragma once

#include <cstddef>

extern "C" {

// Called once per PNG written, with its path.
typedef void (*AdsbtrackFigureWritten)(const char* path, void* context);

// Renders every figure of `results_json` (the text of results.json; estimate CSVs are
// resolved against `results_dir`) into `out_dir`. Returns 0 on success, 2 for bad input
// (a missing or malformed estimate file), 3 when memory ran out (std::bad_alloc, which
// cannot cross the C interface as itself) and 1 for any other failure; on failure `error`
// receives the message (NUL-terminated, truncated to error_size) and no figure is left
// half-written (each PNG is written atomically).
typedef int (*AdsbtrackWriteAllFiguresV1)(const char* results_json, const char* results_dir,
                                          const char* out_dir, const char* results_name,
                                          AdsbtrackFigureWritten written, void* context,
                                          char* error, size_t error_size);

// The figures of a filtered recording (plots/estimate_figures.h). `request_json` is an
// object: "estimates" (path), "input" (path or ""), "format", "origin" ("file" | "track"),
// "central_meridian_deg" (number, absent for the default), "gap_s", "track" (selection),
// "max_tracks", "out" (directory). `skipped` receives the number of aircraft max_tracks
// left out.
// Returns and reports as AdsbtrackWriteAllFiguresV1; either every figure is written or none.
typedef int (*AdsbtrackWriteEstimateFiguresV1)(const char* request_json,
                                               AdsbtrackFigureWritten written, void* context,
                                               size_t* skipped, char* error, size_t error_size);

// As AdsbtrackWriteEstimateFiguresV1, and the request may also hold "units" ("si" |
// "aviation") and "map" ("lonlat" | "enu"); `left_out_count` (when not null) receives the
// number of aircraft max_tracks left out, and `left_out` (when not null) is called with
// "ICAO24 (N rows)" for the longest of them (at most 1000, longest first).
typedef int (*AdsbtrackWriteEstimateFiguresV2)(const char* request_json,
                                               AdsbtrackFigureWritten written, void* context,
                                               AdsbtrackFigureWritten left_out,
                                               void* left_out_context, size_t* left_out_count,
                                               char* error, size_t error_size);

int adsbtrack_write_estimate_figures_v2(const char* request_json, AdsbtrackFigureWritten written,
                                        void* context, AdsbtrackFigureWritten left_out,
                                        void* left_out_context, size_t* left_out_count,
                                        char* error, size_t error_size);

int adsbtrack_write_estimate_figures_v1(const char* request_json, AdsbtrackFigureWritten written,
                                        void* context, size_t* skipped, char* error,
                                        size_t error_size);

int adsbtrack_write_all_figures_v1(const char* results_json, const char* results_dir,
                                   const char* out_dir, const char* results_name,
                                   AdsbtrackFigureWritten written, void* context, char* error,
                                   size_t error_size);
}

inline constexpr const char* kAdsbtrackFiguresSymbol = "adsbtrack_write_all_figures_v1";
inline constexpr const char* kAdsbtrackEstimateFiguresSymbol =
    "adsbtrack_write_estimate_figures_v2";
inline constexpr const char* kAdsbtrackFiguresLibrary = "libadsbtrack_figures.so";
