#!/usr/bin/env python3
"""A hostile tile server on 127.0.0.1 (a free port the system picks) and `fetch-tiles` run against each of its
answers (issue 31): every run must end within 60 s with an error naming the tile (z/x/y) and its URL, write
nothing outside its cache folder (no output, no partial file), read no file outside it, keep no bad tile in the
cache, and take at most 192 MB more memory than a good one-tile run (the control run first; peaks from wait4).

    hostile_tiles.py CLI [CASE...]

The cases (the server's answer to one tile request):
  vrt-local      a GDAL VRT document whose raw band reads a local file (the "secret", outside the cache)
  vrt-remote     a VRT whose source is /vsicurl/ on this server (a request for /leak would be the leak)
  html           a 200 answer that is an HTML page
  zero-bands     a GeoPackage with two raster tables (GDAL opens it with 0 bands)
  huge-pixels    a PNG of 70 bytes declaring 60,000 x 60,000 pixels
  declared-1gib  a valid PNG padded to 1 GiB, Content-Length 1 GiB (streamed, never stored)
  endless        a valid PNG padded with zeros, no Content-Length, up to 1 GiB (streamed)
  gzip-bomb      Content-Encoding gzip: 1 MB that inflates to 1 GiB (a PNG and zeros)
  killed-in-decode  a PNG of 40,000 x 40,000 real pixels (4.7 MB), and fetch-tiles killed (SIGKILL) 1 s after it came:
                 a build that caches before decoding is still decoding then, and leaves the tile in the cache
  trickle        2 KiB a second (above the stall rate), endless: the tile's own time bound
  drip           a Content-Length of 100,000 and then one byte every 2 s
  no-answer      the request is read, and nothing is ever sent
  redirect-file  302 to file:///etc/passwd
  redirect-ftp   302 to ftp:// on a listener of this script's (GDAL's curl followed it; a connection is the failure)
  poisoned-cache the VRT left in the cache by an older build (the server then answers 404; then a good tile)

Exit 0 when every case holds, 1 otherwise; each case prints its exit status, its time and the last line of the
error. The only bound on time is the 60 s per run that issue 31 sets; fetch-tiles' own bounds (10 s under 1 KiB/s,
30 s a tile) end the slowest cases at 10 s and 30 s, the rest within a second, so a loaded machine would have to
double a run's time to fail it. killed-in-decode's kill instant can only make the old build pass, never the fixed
one fail: the fixed build caches a tile only after it decoded. Handlers stop when the client goes away or the
script ends, and the server's threads die with it. The temporary folder is removed when every case held.
"""
import http.server
import os
import shutil
import socket
import socketserver
import struct
import subprocess
import sys
import tempfile
import threading
import time
import zlib

RUN_LIMIT_S = 60      # issue 31: a fetch from a hostile server ends within 60 s
GIB = 1 << 30
Z = 19                # one tile at zoom 19 over the sample orchard
LAT, LON = 12.2333, 109.1148


def tile_xy(lat, lon, z):
    import math
    n = 1 << z
    x = int((lon + 180.0) / 360.0 * n)
    r = math.radians(lat)
    y = int((1.0 - math.log(math.tan(r) + 1.0 / math.cos(r)) / math.pi) / 2.0 * n)
    return x, y


def png(width, height, rgb=(40, 160, 60), idat=None):
    """An RGB PNG of one colour (or with the IDAT given: a header declaring any size)."""
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff)
    if idat is None:
        row = b"\x00" + bytes(rgb) * width
        idat = zlib.compress(row * height, 9)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", idat) + chunk(b"IEND", b""))


GOOD_PNG = png(256, 256)


def vrt_reading(path):
    """A GDAL VRT document whose raw band is the bytes of a local file: GDAL's VRT driver reads any file so."""
    return ('<VRTDataset rasterXSize="256" rasterYSize="256">'
            '<VRTRasterBand dataType="Byte" band="1" subClass="VRTRawRasterBand">'
            '<SourceFilename relativeToVRT="0">%s</SourceFilename>'
            '<ImageOffset>0</ImageOffset><PixelOffset>1</PixelOffset><LineOffset>16</LineOffset>'
            '</VRTRasterBand></VRTDataset>' % path).encode()


def gzip_bomb(head, zeros_mib):
    """gzip of head + zeros_mib MiB of zeros, about 1 KB a MiB: one deflate block after a full flush is repeated
    (the same input after a reset dictionary compresses to the same bytes), so it is built in a second, not the
    20 s that compressing 1 GiB takes."""
    c = zlib.compressobj(9, zlib.DEFLATED, -15)
    first = c.compress(head) + c.flush(zlib.Z_FULL_FLUSH)
    mib = bytes(1 << 20)
    block = c.compress(mib) + c.flush(zlib.Z_FULL_FLUSH)
    last = c.flush(zlib.Z_FINISH)
    crc = zlib.crc32(head)
    for _ in range(zeros_mib):
        crc = zlib.crc32(mib, crc)
    size = (len(head) + zeros_mib * len(mib)) & 0xffffffff
    return b"\x1f\x8b\x08\x00\x00\x00\x00\x00\x02\xff" + first + block * zeros_mib + last + struct.pack("<II", crc & 0xffffffff, size)


def zlib_zeros(n):
    """A zlib stream of n zero bytes, built as gzip_bomb is; zeros' Adler-32 is (n mod 65521) << 16 | 1."""
    c = zlib.compressobj(9, zlib.DEFLATED, -15)
    block = c.compress(bytes(1 << 20)) + c.flush(zlib.Z_FULL_FLUSH)
    whole, rest = divmod(n, 1 << 20)
    last = c.compress(bytes(rest)) + c.flush(zlib.Z_FINISH)
    return b"\x78\xda" + block * whole + last + struct.pack(">I", ((n % 65521) << 16) | 1)


class Server:
    """Answers /CASE/z/x/y.png as the case says; records every path asked for."""

    def __init__(self, secret_path, gpkg_bytes):
        self.stop = threading.Event()
        self.paths = []
        self.mode = {}  # case -> "good" for poisoned-cache's second half
        self.secret_path = secret_path
        self.gpkg = gpkg_bytes
        self.bomb = None
        self.big_png = None
        self.sent = threading.Event()  # killed-in-decode: the whole body has gone out
        # redirect-ftp's target: an FTP greeting to whoever connects, and each connection counted.
        self.ftp = socket.socket()
        self.ftp.bind(("127.0.0.1", 0))
        self.ftp.listen(4)
        self.ftp_port = self.ftp.getsockname()[1]
        self.ftp_connections = 0
        threading.Thread(target=self.answer_ftp, daemon=True).start()
        outer = self

        class Handler(http.server.BaseHTTPRequestHandler):
            def log_message(self, *args):
                pass

            def body(self, data, status=200, headers=()):
                self.send_response(status)
                for k, v in headers:
                    self.send_header(k, v)
                self.send_header("Content-Length", str(len(data)))
                self.end_headers()
                self.wfile.write(data)

            def stream(self, head, total):
                """head, then zeros up to total bytes, until the client goes away."""
                self.wfile.write(head)
                sent, chunk = len(head), bytes(1 << 16)
                while sent < total and not outer.stop.is_set():
                    self.wfile.write(chunk[:min(len(chunk), total - sent)])
                    sent += len(chunk)

            def do_HEAD(self):  # GDAL's /vsicurl/ asks HEAD first: recorded, answered 404
                outer.paths.append(self.path)
                self.send_response(404)
                self.send_header("Content-Length", "0")
                self.end_headers()

            def do_GET(self):
                outer.paths.append(self.path)
                case = self.path.strip("/").split("/")[0]
                port = self.server.server_address[1]
                try:
                    self.answer(case, port)
                except (BrokenPipeError, ConnectionResetError):
                    pass  # the client gave up: what a bound does

            def answer(self, case, port):
                if outer.mode.get(case) == "good":
                    self.body(GOOD_PNG, headers=[("Content-Type", "image/png")])
                elif outer.mode.get(case) == "gone":
                    self.body(b"gone", status=404)
                elif case == "vrt-local":
                    self.body(vrt_reading(outer.secret_path))
                elif case == "vrt-remote":
                    self.body(('<VRTDataset rasterXSize="256" rasterYSize="256"><VRTRasterBand dataType="Byte" band="1">'
                               '<SimpleSource><SourceFilename relativeToVRT="0">/vsicurl/http://127.0.0.1:%d/leak/tile.png'
                               '</SourceFilename><SourceBand>1</SourceBand></SimpleSource></VRTRasterBand></VRTDataset>'
                               % port).encode())
                elif case == "html":
                    self.body(b"<html><body>Rate limited, try later</body></html>", headers=[("Content-Type", "text/html")])
                elif case == "zero-bands":
                    self.body(outer.gpkg)
                elif case == "huge-pixels":
                    self.body(png(60000, 60000, idat=zlib.compress(b"\x00" * 64)))
                elif case == "declared-1gib":
                    self.send_response(200)
                    self.send_header("Content-Type", "image/png")
                    self.send_header("Content-Length", str(GIB))
                    self.end_headers()
                    self.stream(GOOD_PNG, GIB)
                elif case == "endless":
                    self.send_response(200)  # HTTP/1.0 without a length: the body ends when the server closes
                    self.send_header("Content-Type", "image/png")
                    self.end_headers()
                    self.stream(GOOD_PNG, GIB)
                elif case == "gzip-bomb":
                    if outer.bomb is None:
                        outer.bomb = gzip_bomb(GOOD_PNG, 1024)
                    self.body(outer.bomb, headers=[("Content-Type", "image/png"), ("Content-Encoding", "gzip")])
                elif case == "killed-in-decode":
                    if outer.big_png is None:  # 40,000 x 40,000 real pixels: 4.8 GB to inflate, 4.7 MB sent
                        outer.big_png = png(40000, 40000, idat=zlib_zeros(40000 * (1 + 3 * 40000)))
                    self.body(outer.big_png, headers=[("Content-Type", "image/png")])
                    self.wfile.flush()
                    outer.sent.set()
                elif case == "trickle":
                    self.send_response(200)  # steady, above the stall rate, and endless: the tile's own time bound
                    self.send_header("Content-Type", "image/png")
                    self.end_headers()
                    self.wfile.write(GOOD_PNG)
                    for _ in range(300):
                        self.wfile.write(bytes(2048))
                        self.wfile.flush()
                        if outer.stop.wait(1.0):
                            return
                elif case == "drip":
                    self.send_response(200)
                    self.send_header("Content-Type", "image/png")
                    self.send_header("Content-Length", "100000")
                    self.end_headers()
                    for i in range(300):  # 600 s at most; the client leaves long before
                        self.wfile.write(GOOD_PNG[i:i + 1])
                        self.wfile.flush()
                        if outer.stop.wait(2.0):
                            return
                elif case == "no-answer":
                    outer.stop.wait(300)
                elif case in ("redirect-file", "redirect-ftp"):
                    self.send_response(302)
                    self.send_header("Location", "file:///etc/passwd" if case == "redirect-file" else
                                     "ftp://127.0.0.1:%d/tile.png" % outer.ftp_port)
                    self.send_header("Content-Length", "0")
                    self.end_headers()
                else:
                    self.body(b"no such case", status=404)

        class Threading(socketserver.ThreadingMixIn, http.server.HTTPServer):
            daemon_threads = True

        self.httpd = Threading(("127.0.0.1", 0), Handler)
        self.port = self.httpd.server_address[1]
        self.thread = threading.Thread(target=self.httpd.serve_forever, daemon=True)
        self.thread.start()

    def answer_ftp(self):
        while not self.stop.is_set():
            try:
                conn, _ = self.ftp.accept()
            except OSError:
                return
            self.ftp_connections += 1
            try:
                conn.sendall(b"220 hostile_tiles\r\n")
            except OSError:
                pass
            conn.close()

    def close(self):
        self.stop.set()
        self.ftp.close()
        self.httpd.shutdown()
        self.httpd.server_close()


def files_under(root):
    out = []
    for d, _, names in os.walk(root):
        out += [os.path.relpath(os.path.join(d, n), root) for n in names]
    return sorted(out)


def atime_works(path):
    """Whether reading path moves its access time here (relatime moves it when it is older than the change time;
    noatime never does): the control for the no-read check."""
    os.utime(path, (946684800, os.stat(path).st_mtime))  # 2000-01-01
    with open(path, "rb") as f:
        f.read(1)
    works = os.stat(path).st_atime > 946684800 + 1
    os.utime(path, (946684800, os.stat(path).st_mtime))
    return works


def run(cli, url, base, kill_after=None):
    """fetch-tiles of the one tile into base/out/area.tif with base/cache, from base as the current folder, with
    HOME, XDG_CACHE_HOME and TMPDIR inside base too, so any file it writes anywhere but the cache is seen.
    Returns (exit status or None when it passed RUN_LIMIT_S, stderr, seconds, peak resident set in MB)."""
    box = "%.6f,%.6f,%.6f,%.6f" % (LAT, LON, LAT + 1e-5, LON + 1e-5)
    env = dict(os.environ, HOME=os.path.join(base, "home"), XDG_CACHE_HOME=os.path.join(base, "home", ".cache"),
               TMPDIR=os.path.join(base, "tmp"), no_proxy="127.0.0.1", NO_PROXY="127.0.0.1")  # a CI proxy never sees it
    start = time.monotonic()
    with tempfile.TemporaryFile() as errf:
        p = subprocess.Popen([cli, "fetch-tiles", "--url", url, "--box", box, "--zoom", str(Z),
                              "--out", os.path.join(base, "out", "area.tif"), "--cache", os.path.join(base, "cache")],
                             cwd=base, env=env, stdout=subprocess.DEVNULL, stderr=errf)
        rc, kill_at = None, None
        # Reaped here with wait4, for the child's own peak memory (ru_maxrss, KiB).
        while True:
            pid, status, usage = os.wait4(p.pid, os.WNOHANG)
            if pid:
                rc = os.waitstatus_to_exitcode(status)
                break
            now = time.monotonic()
            if now - start > RUN_LIMIT_S:
                p.kill()
                _, _, usage = os.wait4(p.pid, 0)
                break
            if kill_after is not None and kill_after.is_set():
                # SIGKILL (a crash, the power, Ctrl-C at a bad moment) 1 s after the server sent the whole tile,
                # unless it ended before: what it leaves in the cache must be nothing or a whole decoded tile.
                kill_at = kill_at or now + 1.0
                if now >= kill_at:
                    p.kill()
            time.sleep(0.05)
        p.returncode = rc if rc is not None else -9  # reaped already: Popen must not wait for it again
        errf.seek(0)
        err = errf.read().decode(errors="replace")
    return rc, err, time.monotonic() - start, usage.ru_maxrss / 1024.0


# What each case's error must say besides the tile and the URL (why, in the reader's words).
WHY = {
    "vrt-local": "the answer is not a PNG, JPEG, WebP or TIFF image (it begins \"<VRTDataset",
    "vrt-remote": "the answer is not a PNG, JPEG, WebP or TIFF image (it begins \"<VRTDataset",
    "html": "the answer is not a PNG, JPEG, WebP or TIFF image (it begins \"<html>",
    "zero-bands": "the answer is not a PNG, JPEG, WebP or TIFF image (it begins \"SQLite format 3",
    "huge-pixels": "the image declares 60000 x 60000 pixels",
    "declared-1gib": "the server declares a body of 1073741824 bytes (Content-Length), more than the 8 MiB",
    "endless": "the answer ran to more than 8 MiB",
    "gzip-bomb": "the gzip-compressed answer (Content-Encoding: gzip) inflated to more than 8 MiB",
    "killed-in-decode": "the image declares 40000 x 40000 pixels",
    "trickle": "the tile took more than 30 s",
    "drip": "the server stalled: under 1024 bytes a second for 10 s",
    "no-answer": "the server stalled: under 1024 bytes a second for 10 s (no answer at all)",
    "redirect-file": "the server redirected to a URL that is not http(s), which is never followed",
    "redirect-ftp": "the server redirected to a URL that is not http(s), which is never followed",
    "poisoned-cache": "was bad (the answer is not a PNG, JPEG, WebP or TIFF image (it begins \"<VRTDataset",
    # (and then "and was removed; fetched again, the server has no such tile (HTTP 404)": checked in main)
}
# A run's peak memory above the control run's (a good tile: about 56 MB in the gcc build, more under ASan, which
# sanitize.sh runs this with): a bounded run holds at most one 8 MiB body (twice, as curl's buffer and the copy) and
# 2048 x 2048 decoded pixels (12 MB), so 192 MB more is far above what it needs and far below the 2.1 GB the 1 GiB
# tile took.
EXTRA_RSS_MB = 192


def check_run(case, rc, err, took, rss_mb, max_rss_mb, base, tile, tile_url, server, start_paths, secret, check_atime):
    """The problems with one hostile run, as sentences."""
    problems = []
    last = err.strip().splitlines()[-1] if err.strip() else ""
    print("%-16s exit %-4s %5.1f s %5.0f MB  %s" % (case, rc, took, rss_mb, last[:240]))
    if rss_mb > max_rss_mb:
        problems.append("took %.0f MB of memory, more than %.0f (the control run's and %d)" % (rss_mb, max_rss_mb, EXTRA_RSS_MB))
    if rc is None:
        problems.append("did not end within %d s" % RUN_LIMIT_S)
    elif rc == 0:
        problems.append("exit 0: the hostile tile was accepted")
    elif rc == -9 and case == "killed-in-decode":
        pass  # killed by the test, before it could say anything: only what it left is checked
    elif rc < 0:
        problems.append("killed by signal %d (a crash)" % -rc)
    if rc != -9 and (tile not in err or tile_url not in err):
        problems.append("the error does not name the tile %s and its URL %s" % (tile, tile_url))
    if rc != -9 and WHY[case] not in err.replace(tile_url, "URL"):  # the case's name is in its URL
        problems.append("the error does not say why (expected \"%s\")" % WHY[case])
    outside = [f for f in files_under(base) if not f.startswith("cache/")]
    if outside:
        problems.append("files written outside the cache folder: %s" % outside)
    bad_tiles = [f for f in files_under(os.path.join(base, "cache")) if f.endswith(".tile")]
    if bad_tiles:
        problems.append("bad tiles left in the cache: %s" % bad_tiles)
    if server.ftp_connections:
        problems.append("the redirect to ftp:// was followed (%d connections to its target)" % server.ftp_connections)
        server.ftp_connections = 0
    if any(p.startswith("/leak") for p in server.paths[start_paths:]):
        problems.append("the VRT's /vsicurl/ source was fetched: %s" % server.paths[start_paths:])
    if check_atime and os.stat(secret).st_atime > 946684800 + 1:
        problems.append("the local file %s was read" % secret)
        os.utime(secret, (946684800, os.stat(secret).st_mtime))
    return problems


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 64
    cli = os.path.abspath(sys.argv[1])
    cases = sys.argv[2:] or list(WHY)
    for case in cases:
        if case not in WHY:
            print("no case %s (the cases: %s)" % (case, ", ".join(WHY)))
            return 64
    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(here, "fixtures", "hostile-tiles", "two-raster-tables.gpkg"), "rb") as f:
        gpkg = f.read()
    work = tempfile.mkdtemp(prefix="fp-hostile-")
    secret = os.path.join(work, "secret.bin")
    with open(secret, "wb") as f:
        f.write(b"SECRET" * 2000)
    check_atime = atime_works(secret)
    if not check_atime:
        print("note: access times do not move on this file system (noatime), so 'no local file read' rests on the "
              "refusal, the empty output and the server's log alone")
    server = Server(secret, gpkg)
    x, y = tile_xy(LAT, LON, Z)
    tile = "%d/%d/%d" % (Z, x, y)
    failed = []
    try:
        # The control: a good tile from the same server, fetched, cached and written; its peak memory is the base
        # the hostile runs are measured against.
        base = os.path.join(work, "control")
        for d in ("out", "home", "tmp"):
            os.makedirs(os.path.join(base, d))
        server.mode["control"] = "good"
        rc, err, took, control_rss_mb = run(cli, "http://127.0.0.1:%d/control/{z}/{x}/{y}.png" % server.port, base)
        cached = [f for f in files_under(os.path.join(base, "cache")) if f.endswith(".tile")]
        print("%-16s exit %-4s %5.1f s %5.0f MB  %s" % ("control", rc, took, control_rss_mb, (err.strip().splitlines() or [""])[-1]))
        if rc != 0 or not os.path.isfile(os.path.join(base, "out", "area.tif")) or len(cached) != 1:
            print("  FAIL control: a good tile did not give area.tif and one cached tile (exit %s, cached %s); left in %s"
                  % (rc, cached, work))
            return 1
        max_rss_mb = control_rss_mb + EXTRA_RSS_MB
        for case in cases:
            base = os.path.join(work, case)
            for d in ("out", "home", "tmp"):
                os.makedirs(os.path.join(base, d))
            url = "http://127.0.0.1:%d/%s/{z}/{x}/{y}.png" % (server.port, case)
            tile_url = url.replace("{z}/{x}/{y}", tile)
            problems = []
            if check_atime:
                os.utime(secret, (946684800, os.stat(secret).st_mtime))
            if case == "poisoned-cache":
                # A good run fills the cache; its tile is then overwritten with the VRT that reads the local file, as
                # a build that cached before decoding left it, and the server stops serving (404): the cached copy
                # must be refused (not read), removed, and the error say so.
                server.mode[case] = "good"
                rc, err, _, _ = run(cli, url, base)
                cached = [f for f in files_under(os.path.join(base, "cache")) if f.endswith(".tile")]
                if rc != 0 or len(cached) != 1:
                    problems.append("the good run that fills the cache failed (exit %s, cached %s): %s" % (rc, cached, err.strip()))
                os.remove(os.path.join(base, "out", "area.tif"))
                for c in cached:
                    with open(os.path.join(base, "cache", c), "wb") as f:
                        f.write(vrt_reading(secret))
                server.mode[case] = "gone"
            start_paths = len(server.paths)
            server.sent.clear()
            rc, err, took, rss_mb = run(cli, url, base, server.sent if case == "killed-in-decode" else None)
            problems += check_run(case, rc, err, took, rss_mb, max_rss_mb, base, tile, tile_url, server, start_paths, secret,
                                  check_atime)
            if case == "poisoned-cache":
                if "and was removed; fetched again, the server has no such tile (HTTP 404)" not in err:
                    problems.append("the error does not say the bad copy was removed and the server has no such tile (HTTP 404)")
                # Served again: fetched afresh and kept.
                server.mode[case] = "good"
                rc, err, _, _ = run(cli, url, base)
                if rc != 0 or "(0 from the cache)" not in err:
                    problems.append("after the bad cached tile, a good server's tile was not fetched afresh: exit %s, %s" % (rc, err.strip()))
            for p in problems:
                print("  FAIL %s: %s" % (case, p))
            if problems:
                failed.append(case)
    finally:
        server.close()
    if failed:
        print("what the failing runs left: %s" % work)
    else:
        shutil.rmtree(work)
    print("hostile tiles: %d of %d cases held%s" % (len(cases) - len(failed), len(cases),
                                                    "; failed: " + ", ".join(failed) if failed else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
