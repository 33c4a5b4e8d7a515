#!/usr/bin/python3
"""Writes the inputs of the bounded-memory figures of docs/performance.md into a folder:

  nomerge.sbs    10^6 addresses, one MSG,3 each (one every 1 ms): aircraft that never merge
  inview.sbs     10^5 aircraft in view, 3 rounds of MSG,4 + MSG,3 within 3 s
  long.sbs, long_opensky.csv, long_flight.csv, long_modes.csv
                 a sample of each text format plus one 100 MB line

Usage: bench/micro/bounded_inputs.py OUT_DIR [SAMPLES_DIR]
(SAMPLES_DIR: /work/shared by default, for the OpenSky, flight and Mode S samples.)
"""
import os
import sys
import time

START_S = 1.7e9
LONG_BYTES = 100_000_000


def sbs_time(t_s):
    whole = int(t_s)
    ms = int(round((t_s - whole) * 1000))
    if ms == 1000:
        whole, ms = whole + 1, 0
    return time.strftime("%Y/%m/%d,%H:%M:%S", time.gmtime(whole)) + ".%03d" % ms


def main():
    out = sys.argv[1]
    shared = sys.argv[2] if len(sys.argv) > 2 else "/work/shared"
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "nomerge.sbs"), "w") as f:
        for i in range(10**6):
            w = sbs_time(START_S + i * 0.001)
            f.write(f"MSG,3,1,1,{i:06x},1,{w},{w},,30000,,,47.00000,8.00000,,,,,,0\n")
    with open(os.path.join(out, "inview.sbs"), "w") as f:
        for r in range(3):
            for i in range(10**5):
                w = sbs_time(START_S + r + i * 1e-6)
                lat, lon = 47 + (i % 300) * 0.01, 8 + (i // 300) * 0.01 + r * 0.001
                f.write(f"MSG,4,1,1,{i:06x},1,{w},{w},,,194,90,,,0,,,,,0\n")
                f.write(f"MSG,3,1,1,{i:06x},1,{w},{w},,30000,,,{lat:.5f},{lon:.5f},,,,,,0\n")
    w = sbs_time(START_S)
    samples = {
        "long.sbs": f"MSG,3,1,1,abcdef,1,{w},{w},,30000,,,47.0,8.0,,,,,,0\n",
        "long_opensky.csv": open(os.path.join(shared, "samples/opensky-belevingsvlucht-head.csv")).read(),
        "long_flight.csv": open(os.path.join(
            shared, "real-dev/dev01_belevingsvlucht_b737_484506_seg1.csv")).read(),
        "long_modes.csv": open(os.path.join(shared, "samples/modes/pymodes-df17-406b90.csv")).read(),
    }
    for name, text in samples.items():
        with open(os.path.join(out, name), "w") as f:
            f.write(text)
            f.write("MSG,3," if name.endswith(".sbs") else "1,")
            f.write("9" * LONG_BYTES + "\n")


if __name__ == "__main__":
    main()
