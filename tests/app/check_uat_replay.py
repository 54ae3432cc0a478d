#!/usr/bin/env python3
"""svs run --uat FILE as a live, paced FIS-B source, on the shared dump978
capture (no reception times: paced at --uat-rate uplinks per second). A short
run must receive the uplinks that fell due in its wall time, not the whole
capture at once: messages of the source "uat:FILE" in timing.json's datalink
state about rate x wall time, no decode error, NEXRAD blocks held; the summary
line says the same. Exit 77 (skipped) without ../shared/data, unless on CI."""
import json
import os
import re
import subprocess
import sys
import tempfile

svs, capture = sys.argv[1], sys.argv[2]
if not os.path.exists(capture):
    print(f"check_uat_replay: skipped: {capture} is absent")
    sys.exit(1 if os.environ.get("CI") == "true" else 77)
rate = 40.0
out = tempfile.mkdtemp(prefix="svs-uat-run-")
run = subprocess.run([svs, "run", "--uat", capture, "--uat-rate", str(rate), "--frames", "90", "--rate", "30",
                      "--size", "160x120", "--capture-every", "0", "--out-dir", out,
                      "--lat", "37.3", "--lon", "-122.8", "--alt-ft", "8000", "--heading", "0", "--pitch", "0"],
                     capture_output=True, text=True, timeout=300)
timing = json.load(open(os.path.join(out, "timing.json"))) if run.returncode == 0 else {}
datalink = timing.get("context", {}).get("datalink", {})
source = datalink.get("sources", {}).get("uat:" + capture, {})
records = timing.get("records", [])
# Uplink k is due at k / rate from the first frame; the last frame fed what was due at its start.
fed_for = records[-1]["start_s"] - records[0]["start_s"] if records else 0.0
expected = min(704, int(rate * fed_for) + 1)
line = re.search(r"(\d+) of 704 uplinks received, (\d+) messages, (\d+) errors, (\d+) NEXRAD blocks held", run.stdout)
checks = {
    "exit 0": run.returncode == 0,
    "replaying line": "as a FIS-B receiver: 704 uplinks over 17.6 s (no times in the capture: uat_rate_hz)" in run.stdout,
    "paced: the uplinks due by the last frame, not all": source and expected - 3 <= source["messages"] <= expected + 3
        and source["messages"] < 704,
    "no decode error": source and source["decode_errors"] == 0,
    "NEXRAD blocks held": datalink.get("nexrad_blocks", 0) > 0,
    "summary line agrees": line is not None and source and int(line.group(2)) == source["messages"]
        and int(line.group(4)) == datalink.get("nexrad_blocks"),
}
print(f"check_uat_replay: frames over {fed_for:.2f} s, expected about {expected} uplinks, source {json.dumps(source)[:200]}, "
      f"nexrad_blocks {datalink.get('nexrad_blocks')}; {line.group(0) if line else run.stdout[-400:]}")
failed = [k for k, ok in checks.items() if not ok]
if failed:
    print("FAIL:", ", ".join(failed), "\n", run.stderr[-2000:])
    sys.exit(1)
print("check_uat_replay: ok")
