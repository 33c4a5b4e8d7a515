#!/usr/bin/env python3
"""The study's merge under load: a study folder of R regimes x 999 test flights whose task
files are made from a finished study's merged records (test flight i takes flight i mod n's
records, every time set to 1 s), so that `adsbtrack study --merge_only` can be measured at
10^4 flights without running them (docs/performance.md).

    /usr/bin/python3 bench/micro/study_merge_load.py bench/study/paper BIG 10
    /usr/bin/time -v build/bin/adsbtrack study --out=BIG --test_count=999 \
        --train_sizes=7,30,100 --noise_scales=1,2,3,4,5,6,7,8,9,10 --merge_only >/dev/null

The merge checks only that the validation and training sets' dataset.json exist, so those
are written empty.
"""
import json
import os
import sys

FLIGHTS = 999  # the study's largest --test_count


def write(path, document):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        json.dump(document, f)


def timed(methods):
    return {name: dict(record, run_time_s=1.0) for name, record in methods.items()}


def main(source, out, regimes):
    with open(os.path.join(source, "study.json"), encoding="utf-8") as f:
        study = json.load(f)
    config = dict(study["config"], test_count=FLIGHTS)
    write(os.path.join(out, "study-config.json"), config)
    template = study["regimes"][0]
    records = template["flights"]
    sizes = [size["train_flights"] for size in template["sizes"]]
    names = ["flight%03d" % (i + 1) for i in range(FLIGHTS)]
    for k in range(1, regimes + 1):
        regime = os.path.join(out, "regime-%d" % k)
        write(os.path.join(regime, "data", "test", "dataset.json"),
              {"flights": [{"file": name + ".csv", "split": "test"} for name in names]})
        write(os.path.join(regime, "data", "val", "dataset.json"), {})
        write(os.path.join(regime, "data", "train-%d" % max(sizes), "dataset.json"), {})
        for i, name in enumerate(names):
            record = records[i % len(records)]
            write(os.path.join(regime, "test", name + ".json"),
                  {"flight": name, "methods": timed(record["methods"]),
                   "oracle": record["oracle"]})
        for size in template["sizes"]:
            n = size["train_flights"]
            folder = os.path.join(regime, "n%d" % n)
            write(os.path.join(folder, "fit.json"),
                  {"flights": n, "parameters": size["empirical"], "fit": size["empirical_fit"],
                   "seconds": 1.0})
            write(os.path.join(folder, "cv_fit.json"),
                  {"flights": n, "parameters": size["cv"], "seconds": 1.0})
            write(os.path.join(folder, "rnn.json"),
                  {"flights": n, "best_epoch": size["rnn_best_epoch"],
                   "epochs": size["rnn_epochs"], "seconds": 1.0})
            for i, name in enumerate(names):
                by_size = records[i % len(records)]["by_size"][str(n)]
                write(os.path.join(folder, "test", name + ".json"),
                      {"flight": name, "methods": timed(by_size)})


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit("usage: study_merge_load.py FINISHED_STUDY_DIR OUT_DIR REGIMES")
    main(sys.argv[1], sys.argv[2], int(sys.argv[3]))
