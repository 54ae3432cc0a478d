#!/usr/bin/env python3
"""svs sim acting as X-Plane for RREF, end to end with the real programs on
loopback: `svs sim default --rref --rref-port 0` (it prints the port it took)
and, as the client, one of

  monitor: `svs monitor --udp xplane-rref:PORT --xplane-address 127.0.0.1:SIMPORT`
  record:  `svs record --udp xplane-rref:PORT --xplane-address 127.0.0.1:SIMPORT`

The client subscribes to every dataref the display needs; the simulator
answers at the requested 20 Hz with the built-in scenario's flight (procedural
terrain near 46.5N 8.0E, 160 kt on the intermediate segment at the start).
Checked: the simulator's summary counts the 15 subscriptions, their
cancellation when the client stopped, and no bad request or send error;
monitor: its last line has a valid position in the scenario's area and valid
attitude and air data, about 20 replies a second, no decode error; record: the
manifest names the xplane-rref stream and udp.pcap holds about 20 RREF replies
a second, each of the 15 indices with the scenario's values. Truth within
float32 rounding is XPlaneRrefServer.TheDisplaysRrefClientDecodesTheSimulatedFlightOverLoopback."""
import json
import os
import shutil
import re
import signal
import socket
import subprocess
import struct
import sys
import tempfile
import time

svs, mode = sys.argv[1], sys.argv[2]
assert mode in ("monitor", "record"), mode
sim = subprocess.Popen([svs, "sim", "default", "--rref", "--rref-port", "0", "--rref-bind", "127.0.0.1"],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
port = None
deadline = time.monotonic() + 20
while port is None and time.monotonic() < deadline:
    line = sim.stdout.readline()
    if not line:
        break
    m = re.search(r"answering X-Plane RREF subscriptions on \[127\.0\.0\.1\]:(\d+)", line)
    if m:
        port = int(m.group(1))
if port is None:
    sim.kill()
    print("FAIL: svs sim did not say where it answers RREF\n", sim.stderr.read())
    sys.exit(1)

# A free port for the monitor's replies (the monitor takes no port 0).
probe = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
probe.bind(("127.0.0.1", 0))
mon_port = probe.getsockname()[1]
probe.close()
seconds = 3.0
common = ["--udp", f"xplane-rref:{mon_port}", "--bind", "127.0.0.1", "--xplane-address", f"127.0.0.1:{port}",
          "--for", str(seconds)]
out_dir = tempfile.mkdtemp(prefix="svs-rref-record-")
client = subprocess.run([svs, mode] + common + (["--out-dir", out_dir] if mode == "record" else []),
                        capture_output=True, text=True, timeout=30)
time.sleep(0.3)  # the cancellations reach the simulator
sim.send_signal(signal.SIGTERM)
sim_out, sim_err = sim.communicate(timeout=20)

summary = re.search(r"rref: (\d+) requests \((\d+) cancellations, (\d+) bad, (\d+) for datarefs not simulated\), "
                    r"(\d+) subscriptions at the end, (\d+) replies with (\d+) values, \d+ withheld \(failed sensor, no terrain for y_agl\), "
                    r"(\d+) send errors", sim_out)
checks = {f"{mode} exit 0": client.returncode == 0, "simulator summary": summary is not None}
received = 0  # replies the client counted


def udp_payloads(pcap_path):
    """UDP payloads of a microsecond pcap of raw IP packets (svs record's udp.pcap)."""
    with open(pcap_path, "rb") as f:
        data = f.read()
    magic, _, _, _, _, _, linktype = struct.unpack("<IHHiIII", data[:24])
    assert magic == 0xA1B2C3D4 and linktype in (12, 101, 228, 229), (hex(magic), linktype)
    off, out = 24, []
    while off + 16 <= len(data):
        _, _, incl, _ = struct.unpack("<IIII", data[off:off + 16])
        pkt = data[off + 16:off + 16 + incl]
        off += 16 + incl
        ip_len = (pkt[0] & 0x0F) * 4 if pkt[0] >> 4 == 4 else 40
        out.append(pkt[ip_len + 8:])
    return out


if mode == "monitor":
    last = json.loads(client.stdout.strip().splitlines()[-1])
    values = last["values"]
    source = next(v for k, v in last["sources"].items() if k.startswith("xplane-rref"))
    received = source["messages"]

    def valid(name):
        return values[name]["quality"] == "valid"
    checks.update({
        "position valid near 46.5N 8.0E": valid("latitude") and valid("longitude")
            and abs(values["latitude"]["value"] - 46.5) < 0.3 and abs(values["longitude"]["value"] - 8.0) < 0.4,
        "attitude, heading, airspeed, baro valid": all(valid(v) for v in ("pitch", "roll", "heading", "indicated_airspeed",
                                                                         "true_airspeed", "baro_setting")),
        "airspeed of the intermediate segment": 100 < values["indicated_airspeed"]["value"] < 200,
        "no decode error": source["decode_errors"] == 0,
    })
    detail = (f"monitor {received} messages, lat {values['latitude']['value']:.5f} lon {values['longitude']['value']:.5f} "
              f"ias {values['indicated_airspeed']['value']:.1f}")
else:
    with open(os.path.join(out_dir, "manifest.toml")) as f:
        manifest = f.read()
    replies = [p for p in udp_payloads(os.path.join(out_dir, "udp.pcap")) if p[:4] == b"RREF"]
    received = len(replies)
    by_index = {}
    for p in replies:
        for i in range(5, len(p) - 7, 8):
            index, value = struct.unpack("<if", p[i:i + 8])
            by_index.setdefault(index, []).append(value)
    # The display's table order (docs/protocols/xplane.md): 0 latitude, 1 longitude, 7 IAS kt, 14 baro inHg.
    checks.update({
        "manifest names the xplane-rref stream": re.search(r"protocol = ['\"]xplane-rref['\"]", manifest) is not None,
        "every datagram recorded is a reply": received > 0 and all(len(p) >= 13 and (len(p) - 5) % 8 == 0 for p in replies),
        # y_agl (3) is left out: svs sim has no terrain under the aircraft (no radio height).
        "the 14 other indices recorded": sorted(by_index) == [i for i in range(15) if i != 3],
        "scenario latitude/longitude": all(abs(v - 46.5) < 0.3 for v in by_index.get(0, [0]))
            and all(abs(v - 8.0) < 0.4 for v in by_index.get(1, [0])),
        "scenario airspeed and baro": all(100 < v < 200 for v in by_index.get(7, [0]))
            and all(abs(v - 29.92) < 0.05 for v in by_index.get(14, [0])),
    })
    detail = f"record {received} replies in udp.pcap; {client.stdout.strip()}"

checks["about 20 replies a second"] = received >= 0.7 * 20 * seconds
if summary:
    requests, cancels, bad, unknown, left, replies_sent, nvalues, send_errors = map(int, summary.groups())
    withheld = int(re.search(r"(\d+) withheld \(", sim_out).group(1))
    checks.update({
        "15 datarefs subscribed, then cancelled": cancels == 15 and left == 0 and requests >= 30,
        "no bad request, every dataref simulated": bad == 0 and unknown == 0,
        "the replies the client counted": replies_sent >= received,
        "every reply: 14 values, y_agl withheld (no terrain)": nvalues == 14 * replies_sent and withheld == replies_sent,
        "no send error": send_errors == 0,
    })
print(f"sim_rref {mode}: simulator {summary.group(0) if summary else sim_out!r}; {detail}")
shutil.rmtree(out_dir, ignore_errors=True)
failed = [k for k, ok in checks.items() if not ok]
if failed:
    print("FAIL:", ", ".join(failed), "\n", client.stderr, sim_err)
    sys.exit(1)
print(f"sim_rref {mode}: ok")
