#!/usr/bin/env python3
"""svs monitor subscribing to X-Plane by RREF, end to end on loopback: this
script stands in for X-Plane's receive port with its own reading of the
documented layout (struct '<4sxii400s' requests; 'RREF,' + '<if' pairs
replies), independent of the C++ codec. It starts `svs monitor --udp
xplane-rref:PORT --xplane-address 127.0.0.1:XPORT`, answers every dataref
the monitor asks for by the monitor's own indices, and checks the decoded
state in the JSON lines and the cancellation (frequency 0) at exit. Once, it
also sends a reply carrying an index nobody subscribed (99, beside a known
one) and a reply cut short: the monitor's "rref" counters must count exactly
those, and the requests, replies and values this script saw and sent."""
import json
import random
import socket
import struct
import subprocess
import sys
import time

svs = sys.argv[1]
# X-Plane's units, by dataref (docs/protocols/xplane.md).
state = {
    "sim/flightmodel/position/latitude": 22.1,
    "sim/flightmodel/position/longitude": -159.6,
    "sim/flightmodel/position/elevation": 1828.8,
    "sim/flightmodel/position/y_agl": 457.2,
    "sim/flightmodel/position/psi": 91.0,
    "sim/flightmodel/position/theta": 2.5,
    "sim/flightmodel/position/phi": -10.0,
    "sim/flightmodel/position/indicated_airspeed": 110.0,
    "sim/flightmodel/position/true_airspeed": 61.733,
    "sim/flightmodel/position/vh_ind_fpm": -500.0,
    "sim/flightmodel/position/groundspeed": 64.3055,
    "sim/flightmodel/position/hpath": 93.0,
    "sim/flightmodel/position/alpha": 4.0,
    "sim/flightmodel/position/beta": 0.5,
    "sim/cockpit2/gauges/actuators/barometer_setting_in_hg_pilot": 29.92,
}

xp = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
xp.bind(("127.0.0.1", 0))
xp.settimeout(0.05)
port = 44000 + random.randrange(2000)
mon = subprocess.Popen([svs, "monitor", "--udp", f"xplane-rref:{port}", "--bind", "127.0.0.1",
                        "--xplane-address", f"127.0.0.1:{xp.getsockname()[1]}", "--for", "4", "--interval", "0.5"],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)

subscribed, frequency, requests, unknown = {}, {}, 0, []
sent_replies, sent_pairs, oddities_sent = 0, 0, False
display = None
deadline = time.monotonic() + 8.0
while mon.poll() is None and time.monotonic() < deadline:
    try:
        data, display = xp.recvfrom(2048)
        magic, freq, index, path = struct.unpack("<4sxii400s", data)
        assert magic == b"RREF" and len(data) == 413, data[:16]
        path = path.split(b"\0", 1)[0].decode()
        if path not in state:
            unknown.append(path)
        subscribed[index], frequency[index] = path, freq
        requests += 1
    except socket.timeout:
        pass
    live = {i: p for i, p in subscribed.items() if frequency[i] > 0 and p in state}
    if display and live:  # answer at about 20 Hz, in two datagrams as X-Plane may
        items = sorted(live.items())
        for part in (items[: len(items) // 2], items[len(items) // 2:]):
            if not part:
                continue  # one live subscription: one datagram (an empty one would be too_short)
            xp.sendto(b"RREF," + b"".join(struct.pack("<if", i, state[p]) for i, p in part), display)
            sent_replies += 1
            sent_pairs += len(part)
        if not oddities_sent and len(live) == len(state):
            i0, p0 = items[0]
            xp.sendto(b"RREF," + struct.pack("<if", 99, 1.0) + struct.pack("<if", i0, state[p0]), display)
            xp.sendto(b"RREF," + struct.pack("<if", i0, state[p0])[:5], display)  # a body not a multiple of 8
            oddities_sent = True
out, err = mon.communicate(timeout=10)
# The cancellations arrive as the monitor stops.
xp.settimeout(0.5)
try:
    while True:
        data, _ = xp.recvfrom(2048)
        _, freq, index, _ = struct.unpack("<4sxii400s", data)
        frequency[index] = freq
        requests += 1
except socket.timeout:
    pass

last = json.loads(out.strip().splitlines()[-1])
def value(name):
    return last["values"][name]["value"]
source = next(v for k, v in last["sources"].items() if k.startswith("xplane-rref"))
rref, channel = source.get("rref", {}), source.get("channel", {})
checks = {
    "rref counters in the JSON": all(k in rref for k in ("subscriptions_sent", "subscription_errors", "replies_received",
                                                         "replies_decoded", "values_decoded", "unknown_indices", "bad_packets")),
    "subscriptions sent: every request this script got": rref.get("subscriptions_sent") == requests
        and rref.get("subscription_errors") == 0,
    "replies received: all sent, less those after the monitor stopped": oddities_sent
        and 0.8 * (sent_replies + 2) <= rref.get("replies_received", 0) <= sent_replies + 2,
    "one bad packet, the rest decoded": rref.get("bad_packets") == 1
        and rref.get("replies_decoded") == rref.get("replies_received", 0) - 1 == channel.get("decoded", 0) - 1,
    "one unknown index": rref.get("unknown_indices") == 1,
    "values decoded: the known pairs of the decoded replies": 0.8 * sent_pairs <= rref.get("values_decoded", 0) <= sent_pairs + 1,
    "no unknown datarefs asked for": not unknown,
    "all 15 datarefs subscribed": len(subscribed) == len(state),
    "every subscription cancelled at exit": all(f == 0 for f in frequency.values()),
    "latitude 22.1": abs(value("latitude") - 22.1) < 1e-5,
    "longitude -159.6": abs(value("longitude") + 159.6) < 1e-5,
    "altitude 6000 ft": abs(value("altitude_msl") - 6000.0) < 0.01,
    "baro 1013.2 hPa": abs(value("baro_setting") - 1013.2) < 0.1,
    "roll -10": abs(value("roll") + 10.0) < 1e-5,
}
print(f"monitor_rref: {requests} requests, {len(subscribed)} datarefs, {sent_replies} replies ({sent_pairs} pairs) sent + 2 odd; "
      f"rref counters {json.dumps(rref)}; last line {json.dumps(last)[:300]}...")
failed = [k for k, ok in checks.items() if not ok]
if failed:
    print("FAIL:", ", ".join(failed), "\n", err)
    sys.exit(1)
print("monitor_rref: ok")
