#!/usr/bin/env python3
"""Drives a real FlightGear (or JSBSim) for scripts/flightgear-e2e.sh.

fly:     starts fgfs headless with both SVS outputs (generic svs.xml and native
         FDM), records every datagram (wall time, protocol, hex) while sampling
         FlightGear's own property values over its telnet property server,
         first flying, then with the simulation frozen.
jsbsim:  runs JSBSim with an output directive sending native FDM and records it.
compare: pairs the datagrams decoded by flightgear_capture_decode with the
         property samples and prints the max error per field per format.
"""
import argparse, json, math, os, select, signal, socket, subprocess, sys, time

# Property paths per decoded field, and the scale from property to display unit.
GENERIC = {
    "lat_deg": ("/position/latitude-deg", 1), "lon_deg": ("/position/longitude-deg", 1),
    "alt_ft": ("/position/altitude-ft", 1), "agl_ft": ("/position/altitude-agl-ft", 1),
    "pitch_deg": ("/orientation/pitch-deg", 1), "roll_deg": ("/orientation/roll-deg", 1),
    "heading_deg": ("/orientation/heading-deg", 1), "ias_kt": ("/velocities/airspeed-kt", 1),
    "tas_kt": ("/instrumentation/airspeed-indicator/true-speed-kt", 1),
    "vs_fpm": ("/velocities/vertical-speed-fps", 60), "gs_kt": ("/velocities/groundspeed-kt", 1),
    "track_deg": ("/orientation/track-deg", 1), "aoa_deg": ("/orientation/alpha-deg", 1),
    "sideslip_deg": ("/orientation/side-slip-deg", 1),
    "baro_hpa": ("/instrumentation/altimeter/setting-hpa", 1),
}
NATIVE = {
    "lat_deg": ("/position/latitude-deg", 1), "lon_deg": ("/position/longitude-deg", 1),
    "alt_ft": ("/position/altitude-ft", 1), "agl_ft": ("/position/altitude-agl-ft", 1),
    "pitch_deg": ("/orientation/pitch-deg", 1), "roll_deg": ("/orientation/roll-deg", 1),
    "heading_deg": ("/orientation/heading-deg", 1), "cas_kt": ("/velocities/airspeed-kt", 1),
    "tas_kt": ("/fdm/jsbsim/velocities/vtrue-kts", 1),
    "vs_fpm": ("/velocities/vertical-speed-fps", 60), "gs_kt": ("/velocities/groundspeed-kt", 1),
    "track_deg": ("/orientation/track-deg", 1), "aoa_deg": ("/orientation/alpha-deg", 1),
    "sideslip_deg": ("/orientation/side-slip-deg", 1),
}
PROPS = sorted({p for p, _ in list(GENERIC.values()) + list(NATIVE.values())})
ANGLES = {"heading_deg", "track_deg", "roll_deg"}


def receivers(ports):
    socks = {}
    for proto, port in ports.items():
        s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        s.bind(("127.0.0.1", port))
        socks[s] = proto
    return socks


def drain(socks, out, counts, until):
    while True:
        left = until - time.time()
        if left <= 0:
            return
        r, _, _ = select.select(list(socks), [], [], min(left, 0.2))
        for s in r:
            d = s.recv(65536)
            counts[socks[s]] = counts.get(socks[s], 0) + 1
            out.write("%.6f %s %s\n" % (time.time(), socks[s], d.hex()))


class Telnet:
    def __init__(self, port, timeout):
        end = time.time() + timeout
        while True:
            try:
                self.s = socket.create_connection(("127.0.0.1", port), timeout=30)
                break
            except OSError:
                if time.time() > end:
                    raise
                time.sleep(2)
        self.f = self.s.makefile("rwb")
        self.f.write(b"data\r\n")
        self.f.flush()

    def get_many(self, paths):
        # All requests at once: FlightGear answers them in one frame, so the
        # values are one consistent snapshot.
        self.f.write("".join("get %s\r\n" % p for p in paths).encode())
        self.f.flush()
        return [self.f.readline().decode().strip() for _ in paths]

    def set(self, path, value):
        self.f.write(("set %s %s\r\n" % (path, value)).encode())
        self.f.flush()


def stop(p):
    if p.poll() is not None:
        return
    os.killpg(p.pid, signal.SIGTERM)
    try:
        p.wait(timeout=20)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        p.wait()


def start_fgfs(a):
    """FlightGear's c172p in the air near a.airport, both outputs at a.rate, telnet, nothing drawn."""
    env = dict(os.environ, DBUS_FATAL_WARNINGS="0")
    env.setdefault("GALLIUM_DRIVER", "softpipe")  # llvmpipe (Mesa 22.3, LLVM 15) crashes compiling FlightGear's shaders
    where = ["--lat=%g" % a.lat, "--lon=%g" % a.lon] if a.lat is not None else ["--airport=" + a.airport]
    cmd = [a.fgfs, "--fg-root=" + a.fg_root, "--aircraft=c172p"] + where + ["--in-air",
           "--altitude=%g" % a.altitude, "--vc=100", "--heading=%g" % a.heading, "--timeofday=noon",
           "--generic=socket,out,%d,127.0.0.1,%d,udp,svs" % (a.rate, a.generic_port),
           "--native-fdm=socket,out,%d,127.0.0.1,%d,udp" % (a.rate, a.native_port),
           "--telnet=%d" % a.telnet_port, "--disable-sound", "--disable-splash-screen", "--geometry=320x240",
           "--disable-terrasync", "--disable-ai-models", "--disable-clouds", "--fog-fastest",
           "--disable-random-objects", "--disable-random-vegetation", "--disable-random-buildings",
           "--prop:/sim/rendering/shaders/quality-level=0"]
    if a.elevator_trim is not None:
        cmd.append("--prop:/controls/flight/elevator-trim=%g" % a.elevator_trim)
    # Nothing needs drawing: the display is the SVS. Frame rate with softpipe rises from ~1 to the I/O rate.
    for m in ("terrain", "models", "aircraft", "clouds", "lights", "particles"):
        cmd.append("--prop:/sim/rendering/draw-mask/%s=false" % m)
    log = open(a.log, "w")
    return subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env, start_new_session=True)


def wait_running(a, fg, idle):
    """Telnet to FlightGear once it listens, and wait until its scenery is loaded; idle(s) runs meanwhile."""
    tn = None
    t0 = time.time()
    while tn is None:
        idle(1)
        if fg.poll() is not None:
            sys.exit("fgfs exited with %d during start-up (see %s)" % (fg.returncode, a.log))
        try:
            tn = Telnet(a.telnet_port, 1)
        except OSError:
            if time.time() - t0 > a.startup_s:
                sys.exit("fgfs telnet did not open in %d s" % a.startup_s)
    while tn.get_many(["/sim/sceneryloaded"])[0] != "true":
        idle(1)
    idle(5)
    print("fgfs running after %.0f s" % (time.time() - t0), flush=True)
    return tn


def record(a):
    """A real FlightGear flight recorded by `svs record` (the command after "--"): FlightGear starts,
    the recorder starts once the scenery is loaded, the c172p banks gently right and back for a.fly_s
    seconds, then the recorder gets SIGINT and writes its manifest."""
    if not os.environ.get("DISPLAY"):
        sys.exit("record: DISPLAY is not set (run under Xvfb)")
    fg = start_fgfs(a)
    rec = None
    try:
        tn = wait_running(a, fg, time.sleep)
        rec = subprocess.Popen(a.jsbsim_cmd)
        time.sleep(1)
        tn.set("/controls/flight/aileron", "0.03")  # a gentle right bank: the terrain moves across the view
        time.sleep(a.fly_s / 2)
        tn.set("/controls/flight/aileron", "-0.03")
        time.sleep(a.fly_s / 2)
        rec.send_signal(signal.SIGINT)
        rc = rec.wait(30)
        rec = None
        if rc != 0:
            sys.exit("svs record exited with %d" % rc)
    finally:
        if rec is not None:
            rec.kill()
        stop(fg)


def fly(a):
    if not os.environ.get("DISPLAY"):
        sys.exit("fly: DISPLAY is not set (run under Xvfb)")
    cap = open(a.capture, "w")
    samples = open(a.samples, "w")
    socks = receivers({"fgfs": a.generic_port, "fgfs-native": a.native_port})  # before fgfs starts sending
    counts = {}
    fg = start_fgfs(a)
    try:
        tn = wait_running(a, fg, lambda secs: drain(socks, cap, counts, time.time() + secs))
        for phase, secs in (("flying", a.fly_s), ("frozen", a.frozen_s)):
            if phase == "frozen":
                tn.set("/sim/freeze/master", "true")
                tn.set("/sim/freeze/clock", "true")
                drain(socks, cap, counts, time.time() + 2)
            cap.write("# phase %s %.6f\n" % (phase, time.time()))
            end = time.time() + secs
            while time.time() < end:
                vals = tn.get_many(PROPS)
                samples.write(json.dumps({"t": time.time(), "phase": phase, "values": dict(zip(PROPS, vals))}) + "\n")
                drain(socks, cap, counts, time.time() + 0.25)
        cap.write("# phase end %.6f\n" % time.time())
    finally:
        stop(fg)
    print("received: " + ", ".join("%s %d" % kv for kv in sorted(counts.items())), flush=True)


def jsbsim(a):
    cap = open(a.capture, "w")
    socks = receivers({"fgfs-native": a.native_port})
    counts = {}
    log = open(a.log, "w")
    p = subprocess.Popen(a.jsbsim_cmd, stdout=log, stderr=subprocess.STDOUT, cwd=a.jsbsim_cwd, start_new_session=True)
    end = time.time() + a.fly_s
    while time.time() < end and p.poll() is None:
        drain(socks, cap, counts, time.time() + 0.5)
    drain(socks, cap, counts, time.time() + 0.5)
    stop(p)
    print("received: " + ", ".join("%s %d" % kv for kv in sorted(counts.items())), flush=True)


def phases(capture):
    marks = []
    for line in open(capture):
        if line.startswith("# phase"):
            _, _, name, t = line.split()
            marks.append((name, float(t)))
    return marks


def field_errors(f, s, table):
    out = {}
    for k, (path, scale) in table.items():
        if k not in f:
            continue
        try:
            ref = float(s["values"][path]) * scale
        except (KeyError, ValueError):
            continue
        e = f[k] - ref
        if k in ANGLES:
            e = (e + 180) % 360 - 180
        if k == "lat_deg":
            e *= 111320.0  # metres
        if k == "lon_deg":
            e *= 111320.0 * math.cos(math.radians(f["lat_deg"]))
        out[k] = abs(e)
    return out


def compare(a):
    decoded = [json.loads(l) for l in open(a.decoded)]
    summary = [d for d in decoded if "summary" in d]
    frames = [d for d in decoded if "t" in d]
    samples = [json.loads(l) for l in open(a.samples)]
    ok = True
    for s in summary:
        print("%s: %d messages decoded, %d errors %s" % (s["summary"], s["messages"], s["decode_errors"], s["errors_by_kind"] or ""))
        ok &= s["decode_errors"] == 0
    for proto, table in (("fgfs", GENERIC), ("fgfs-native", NATIVE)):
        mine = [f for f in frames if f["protocol"] == proto and "error" not in f]
        if not mine:
            print("%s: no datagrams" % proto)
            ok = False
            continue
        for phase in ("flying", "frozen"):
            ss = [s for s in samples if s["phase"] == phase]
            worst, skew = {}, 0.0
            for s in ss:
                # FlightGear answers the telnet request and sends its datagrams in
                # the same frame loop, but the FDM may step between the two: of the
                # datagrams next to the nearest in time, take the one whose position
                # matches (the same FDM step), then compare every field with it.
                i = min(range(len(mine)), key=lambda j: abs(mine[j]["t"] - s["t"]))
                cands = mine[max(0, i - 1):i + 2]
                f = min(cands, key=lambda f: field_errors(f, s, table).get("lat_deg", 0) + field_errors(f, s, table).get("lon_deg", 0))
                skew = max(skew, abs(f["t"] - s["t"]))
                for k, e in field_errors(f, s, table).items():
                    worst[k] = max(worst.get(k, 0.0), e)
            units = {"lat_deg": "m", "lon_deg": "m"}
            cells = ["%s %.4g%s" % (k.replace("_deg", "").replace("_ft", " ft").replace("_kt", " kt").replace("_fpm", " fpm").replace("_hpa", " hPa"),
                                    v, " " + units[k] if k in units else "") for k, v in worst.items()]
            print("%s %s (%d samples, max pairing skew %.0f ms): max |error| %s" % (proto, phase, len(ss), skew * 1000, "; ".join(cells)))
            if phase == "frozen":
                # Frozen: the same state on both sides, so only the encoding's resolution remains.
                # (native: FlightGear's FDM position differs from /position/* by up to ~0.15 m, measured)
                limits = {"lat_deg": 0.5, "lon_deg": 0.5, "alt_ft": 0.1, "pitch_deg": 0.01, "roll_deg": 0.01,
                          "heading_deg": 0.01}
                for k, lim in limits.items():
                    if worst.get(k, 0.0) > lim:
                        print("  FAIL: %s error %.4g > %g" % (k, worst[k], lim))
                        ok = False
    print("flightgear-e2e: %s" % ("ok" if ok else "FAILED"))
    return 0 if ok else 1


# JSBSim CSV columns (its own values) per decoded native-FDM field.
JSBSIM_TRUTH = {
    "lat_deg": "position/lat-geod-deg", "lon_deg": "position/long-gc-deg", "alt_ft": "position/h-sl-ft",
    "agl_ft": "position/h-agl-ft", "roll_deg": "attitude/phi-deg", "pitch_deg": "attitude/theta-deg",
    "heading_deg": "attitude/psi-deg", "aoa_deg": "aero/alpha-deg", "sideslip_deg": "aero/beta-deg",
    "cas_kt": "velocities/vc-kts", "tas_kt": "velocities/vtrue-kts", "vs_fpm": "velocities/h-dot-fps",
}


def steadiness(rows):
    """How steady JSBSim's approach was (sim/flightgear/jsbsim/script.xml): the
    spread of roll, pitch, vertical speed and airspeed over its own CSV rows.
    Steady: |roll| < 3 deg, pitch within 2.5 deg, vertical speed within 300
    ft/min, airspeed within 10 kt, a descent throughout."""
    def col(name):
        return [r[name] for r in rows if name in r]
    roll, pitch = col("attitude/phi-deg"), col("attitude/theta-deg")
    vs = [v * 60 for v in col("velocities/h-dot-fps")]
    cas = col("velocities/vc-kts")
    if not (roll and pitch and vs and cas):
        return False, "no attitude / speed columns"
    ok = (max(abs(v) for v in roll) < 3 and max(pitch) - min(pitch) < 2.5 and max(vs) - min(vs) < 300
          and max(cas) - min(cas) < 10 and max(vs) < 0)
    return ok, ("roll %.2f..%.2f deg, pitch %.2f..%.2f deg, vertical speed %.0f..%.0f ft/min, CAS %.1f..%.1f kt over %d rows"
                % (min(roll), max(roll), min(pitch), max(pitch), min(vs), max(vs), min(cas), max(cas), len(rows)))


def compare_jsbsim(a):
    import csv
    rows = []
    with open(a.truth) as f:
        for r in csv.DictReader(f):
            rows.append({k.strip().replace("/fdm/jsbsim/", ""): float(v) for k, v in r.items()})
    decoded = [json.loads(l) for l in open(a.decoded)]
    frames = [d for d in decoded if "t" in d and "error" not in d]
    summary = [d for d in decoded if "summary" in d]
    for s in summary:
        print("jsbsim %s: %d messages decoded, %d errors %s, %d rows in JSBSim's own CSV" % (
            s["summary"], s["messages"], s["decode_errors"], s["errors_by_kind"] or "", len(rows)))
    worst = {}
    for f in frames:
        # The CSV row of the same step: the nearest state (the aircraft moves metres a step).
        r = min(rows, key=lambda r: abs(r["position/lat-geod-deg"] - f["lat_deg"]) + abs(r["position/long-gc-deg"] - f["lon_deg"])
                + abs(r["position/h-sl-ft"] - f["alt_ft"]) * 1e-6)
        for k, col in JSBSIM_TRUTH.items():
            if k not in f or col not in r:
                continue
            ref = r[col] * (60 if k == "vs_fpm" else 1)
            e = f[k] - ref
            if k in ANGLES:
                e = (e + 180) % 360 - 180
            if k == "lat_deg":
                e *= 111320.0
            if k == "lon_deg":
                e *= 111320.0 * math.cos(math.radians(f["lat_deg"]))
            worst[k] = max(worst.get(k, 0.0), abs(e))
    print("jsbsim fgfs-native (%d datagrams): max |error| %s" % (len(frames), "; ".join(
        "%s %.4g%s" % (k, v, " m" if k in ("lat_deg", "lon_deg") else "") for k, v in worst.items())))
    steady, how = steadiness(rows)
    print("jsbsim approach: %s (%s)" % ("steady" if steady else "NOT steady", how))
    ok = (bool(frames) and all(s["decode_errors"] == 0 for s in summary) and worst.get("lat_deg", 1e9) < 1
          and worst.get("lon_deg", 1e9) < 1 and steady)
    print("jsbsim-e2e: %s" % ("ok" if ok else "FAILED"))
    return 0 if ok else 1


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mode", choices=["fly", "record", "jsbsim", "compare", "compare-jsbsim"])
    ap.add_argument("--fgfs", default="/usr/games/fgfs")
    ap.add_argument("--fg-root", default="/usr/share/games/flightgear")
    ap.add_argument("--airport", default="PHLI")
    ap.add_argument("--rate", type=int, default=10)
    ap.add_argument("--heading", type=float, default=90)
    ap.add_argument("--altitude", type=float, default=3000)
    ap.add_argument("--lat", type=float)  # with --lon: start there instead of at --airport
    ap.add_argument("--lon", type=float)
    ap.add_argument("--elevator-trim", type=float)
    ap.add_argument("--generic-port", type=int, default=5500)
    ap.add_argument("--native-port", type=int, default=5501)
    ap.add_argument("--telnet-port", type=int, default=5401)
    ap.add_argument("--startup-s", type=int, default=300)
    ap.add_argument("--fly-s", type=float, default=20)
    ap.add_argument("--frozen-s", type=float, default=5)
    ap.add_argument("--capture")
    ap.add_argument("--samples")
    ap.add_argument("--decoded")
    ap.add_argument("--log")
    ap.add_argument("--jsbsim-cwd")
    ap.add_argument("--truth")
    argv = sys.argv[1:]
    rest = argv.index("--") if "--" in argv else len(argv)
    a = ap.parse_args(argv[:rest])
    a.jsbsim_cmd = argv[rest + 1:]  # jsbsim, record: the command after "--"
    if a.mode == "fly":
        fly(a)
    elif a.mode == "record":
        record(a)
    elif a.mode == "jsbsim":
        jsbsim(a)
    elif a.mode == "compare-jsbsim":
        sys.exit(compare_jsbsim(a))
    else:
        sys.exit(compare(a))


if __name__ == "__main__":
    main()
