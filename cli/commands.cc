// The command table. Each entry's run function is defined in cli/cli_<name>.cc.
#include "cli/command.h"

namespace adsbtrack {

int RunFilterCommand();
int RunTrackCommand();
int RunSimulateCommand();
int RunPlotCommand();
int RunTuneCommand();
int RunBenchCommand();
int RunGateCommand();
int RunTrainCommand();
int RunStudyCommand();
int RunCrossvalCommand();

const std::vector<Command>& AllCommands() {
  static const std::vector<Command> kCommands = {
      {"simulate", "simulate --out=DIR [--seed=N] [--count=10] [--preset=paper] [--noise_scale=1]",
       "fixed-wing flights (UAVs; light aircraft and airliners with --preset=light|airliner|"
       "broad) with ADS-B observations; writes DIR/dataset.json and one CSV per flight",
       {"out", "seed", "count", "preset", "noise_scale"},
       &RunSimulateCommand},
      {"filter",
       "filter (--input=FILE|- | --connect=HOST:PORT) --output=FILE|- [--method=imm] [--smooth] "
       "[--params=JSON] [--model=FILE] [--metrics=JSON] [--format=auto] [--export=csv|geojson|kml] "
       "[--origin=file|track] [--altitude=auto|geo|baro] [--kf6d_dt=real|unit]\n"
       "[--noise=estimate|broadcast]",
       "runs one filter over one flight (or every aircraft of a feed) and writes the "
       "estimates; with truth columns, --metrics writes the error figures",
       {"input", "output", "method", "params", "model", "metrics", "format",
        "central_meridian_deg", "gap_s", "strict", "noise_estimate", "smooth",
        "origin", "export", "altitude", "kf6d_dt", "noise", "connect", "max_reconnects",
        "status_every_s"},
       &RunFilterCommand,
       {{"format", "input format: auto | flight | cartesian | opensky | sbs | avr | beast | "
                   "modes-csv; with --connect: auto | sbs | avr | beast"},
        {"connect", "record the feed at this TCP address HOST:PORT (dump1090/readsb: SBS-1 on "
                    "30003, AVR on 30002, Beast on 30005) until the peer closes the connection "
                    "or SIGINT/SIGTERM, then filter the recording (instead of --input)"}}},
      {"track",
       "track --output=FILE|- [--connect=HOST:PORT] [--input_format=auto|sbs|avr|beast] "
       "[--format=csv|jsonl] [--method=imm] [--params=JSON] [--model=FILE] "
       "[--drop_after_s=300] [--max_aircraft=10000] [--max_reconnects=-1] "
       "[--noise=estimate|broadcast]",
       "live tracking: SBS-1 lines, AVR text or Beast binary from standard input or a TCP feed "
       "(dump1090/readsb ports 30003, 30002, 30005), one estimate per position written as "
       "soon as it is processed",
       {"output", "connect", "format", "method", "params", "model", "drop_after_s",
        "max_aircraft", "max_reconnects", "status_every_s", "gap_s", "altitude", "input_format",
        "noise"},
       &RunTrackCommand,
       {{"output", "estimates file, or - for standard output (written as they come)"},
        {"format", "output format: csv | jsonl (auto: csv)"},
        {"method", "raw | imm | rnn | adaptive (kf6d needs the whole track)"},
        {"params", "parameters JSON (docs/interfaces.md); default for imm: the noise estimated "
                   "online from each aircraft's last 600 messages (core/noise/online_track_noise.h)"}}},
      {"tune",
       "tune --input=CSV[,CSV...] --output=JSON [--objective=rmse|likelihood] [--params=JSON] "
       "[--init=JSON] [--starts=8] [--threads=2] [--max_iterations=30] [--polish_iterations=200] "
       "[--perturbation_rounds=4] [--perturbation_samples=64] [--kicks=2] [--kick_factor=1.5] "
       "[--final_cloud_samples=256] | tune --input=CSV[,CSV...] --list_outputs --out=DIR",
       "Ceres finds the constant parameters that minimise position RMSE: one flight gives its "
       "oracle (\"perfect\") parameters, several a joint fit (\"empirical\"); "
       "--objective=likelihood fits without truth",
       {"input", "output", "params", "objective", "starts", "threads", "init", "max_iterations",
        "polish_iterations", "perturbation_rounds", "perturbation_samples", "kicks", "kick_factor",
        "final_cloud_samples", "format",
        "central_meridian_deg", "gap_s", "strict", "list_outputs", "out"},
       &RunTuneCommand,
       {{"out", "with --list_outputs: the folder the per-flight fits go to (not created)"}}},
      {"train",
       "train --dataset=DIR/dataset.json --output=MODEL [--epochs=15] [--params=EMPIRICAL.json] "
       "[--seed=N] [--lr=3e-4] [--l1=1e-6] [--threads=2] [--features=paper] [--horizon_windows=2] "
       "[--batch_flights=0] [--sigma_base=model]",
       "trains the RNN-enhanced IMM-KF end to end on the dataset's train split, selects on val",
       {"dataset", "output", "epochs", "params", "seed", "lr", "l1", "threads", "features",
        "hidden", "window", "sigma_factor", "sigma_base", "chunk_windows",
        "batch_flights",
        "horizon_windows", "max_gradient_norm", "window_loss", "max_iterations", "polish_iterations",
        "perturbation_rounds", "perturbation_samples", "kicks", "kick_factor",
        "final_cloud_samples", "gap_s", "strict"},
       &RunTrainCommand,
       {{"seed", "the network's initial weights derive from it"},
        {"output", "the model file (written to a temporary name, then renamed)"},
        {"params", "the empirical parameters JSON (the first window's sigmas and the sigma "
                   "mapping's base); default: the joint fit over the train split"},
        {"threads", "training flights run on this many threads (the result does not depend "
                    "on it)"},
        {"max_iterations", "the joint fit (without --params): LM iterations per start"},
        {"polish_iterations", "the joint fit (without --params): BFGS polish iterations"}}},
      {"bench",
       "bench --dataset=DIR/dataset.json --out=DIR [--protocol=paper|loo] [--quick] "
       "[--epochs=15] [--seed=N] [--threads=2]",
       "every method (raw, kf6d, empirical, oracle, oracle-tv, adaptive, rnn) on a dataset: "
       "results.json, results.md, estimate CSVs and figures",
       {"dataset", "out", "protocol", "quick", "epochs", "seed", "threads"},
       &RunBenchCommand,
       {{"seed", "the RNN's initial weights derive from it (the dataset has its own seed)"},
        {"threads", "threads for the joint fit, the RNN training and the per-flight oracles "
                    "(the results do not depend on it)"}}},
      {"crossval",
       "crossval --inputs=FILE[,FILE...] --out=DIR [--params=JSON] [--seed=N] "
       "[--bootstrap_resamples=10000] [--single_aircraft_block_s=120] "
       "[--hold_out_phase=4 | --all_phases] [--format=auto] [--gap_s=30] [--strict] "
       "[--altitude=auto|geo|baro] [--noise=estimate|broadcast]",
       "the truth-free benchmark on real recordings: every 5th fix of each aircraft held out, "
       "raw interpolation and extrapolation, filter, filter --smooth, kf6d and kf6d-smoother "
       "scored at them; crossval.json, crossval.md (docs/crossval.md)",
       {"inputs", "out", "params", "seed", "bootstrap_resamples", "single_aircraft_block_s",
        "hold_out_phase", "all_phases", "format", "gap_s", "strict", "altitude", "noise"},
       &RunCrossvalCommand,
       {{"seed", "the bootstrap's resampling of aircraft derives from it"},
        {"bootstrap_resamples", "bootstrap resamples of each interval"},
        {"params", "parameters JSON: adds the methods params and params-smooth (filter "
                   "--params=JSON without and with --smooth)"},
        {"out", "output directory (created if missing): crossval.json, crossval.md"}}},
      {"study",
       "study --out=DIR [--seed=N] [--test_seed=N] [--test_count=40] [--val_count=10] "
       "[--train_sizes=7,30,100,300] [--noise_scales=0.3,1,3] [--epochs=15] [--features=paper] "
       "[--batch_flights=0] [--threads=2] [--quick] [--list_tasks | --task=ID | --merge_only]",
       "the multi-flight study: simulated test, validation and nested training sets from their "
       "own seeds, every method per training size and noise regime; study.json, study.md, "
       "figures; resumable (existing task outputs are kept). --list_tasks, --task and "
       "--merge_only run it piece by piece (python3 -m adsbtrack.distributed does so on Dask)",
       {"out", "seed", "test_seed", "test_count", "val_count", "train_sizes", "noise_scales",
        "preset", "test_preset", "epochs", "features", "batch_flights", "threads", "quick",
        "bootstrap_resamples", "list_tasks", "task", "merge_only"},
       &RunStudyCommand,
       {{"seed", "the training set's simulation seed (the validation set's is seed + 1) and the "
                 "RNN's initial weights"},
        {"threads", "tasks run side by side on this many cores (the results do not depend on "
                    "it)"},
        {"quick", "CI: small sets (6 test, 2 validation, sizes 3,6, noise x1 unless given), "
                  "one tuning start, at most 3 epochs"},
        {"preset", "the training and validation flights' simulation preset: paper | harsh | "
                   "light | airliner | broad"},
        {"features", "the RNN's inputs, groups joined by '+': paper, innov, nis, mu, dt, speed "
                     "(train --help, docs/rnn.md)"},
        {"batch_flights", "the RNN's flights per mini-batch (0: all training flights); "
                          "recorded in study-config.json when not 0"}}},
      {"gate",
       "gate --results=R.json --baseline=bench/gate/baseline.json [--repeat=R2.json] "
       "[--tolerance_pct=2]",
       "CI accuracy gate: fails (exit 1) when a method's total RMSE worsens beyond the "
       "tolerance or two runs of one seed differ",
       {"results", "baseline", "repeat", "tolerance_pct"},
       &RunGateCommand},
      {"plot",
       "plot --results=DIR/results.json --out=DIR | plot --estimates=EST.csv [--input=RAW] "
       "[--track=ICAO24[:SEGMENT]] [--max_tracks=20] [--units=si|aviation|fl] "
       "[--map=lonlat|enu] --out=DIR",
       "the figures again from saved results, or per aircraft of an estimate CSV (map, "
       "altitude, speed, NIS, mode probabilities, innovations), an overview map and "
       "index.html; off-screen, PNG",
       {"results", "out", "estimates", "input", "format", "origin", "central_meridian_deg",
        "gap_s", "altitude", "track", "max_tracks", "units", "map"},
       &RunPlotCommand,
       {{"input", "with --estimates: the raw messages they were made from (any format filter "
                  "reads), drawn as dots"},
        {"origin", "with --input: the --origin filter had (file | track), so that the raw "
                   "messages are projected into the estimates' grid"},
        {"central_meridian_deg", "with --input: the --central_meridian_deg filter had"},
        {"gap_s", "with --input: the --gap_s filter had (how the feed is split into tracks)"},
        {"altitude", "with --input: the --altitude filter had (auto | geo | baro), so that the "
                     "raw altitudes are the ones filtered"}}},
  };
  return kCommands;
}

}  // namespace adsbtrack
