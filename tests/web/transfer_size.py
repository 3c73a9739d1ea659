#!/usr/bin/env python3
"""The page's transfer, as a browser that accepts Brotli gets it from web/serve.py: each large file
comes Brotli-encoded and decodes to the built file's own bytes, and index.html plus the three stay
within the page's budget (issue 29: 800 kB), which the test prints.
Usage: transfer_size.py SITE_FOLDER
"""
import gzip
import os
import subprocess
import sys
import tempfile
import time
import urllib.request

import brotli

BUDGET_KB = 800
SERVE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "web", "serve.py")


def fetch(port, name):
    request = urllib.request.Request(f"http://127.0.0.1:{port}/{name}", headers={"Accept-Encoding": "br, gzip"})
    with urllib.request.urlopen(request, timeout=30) as answer:
        return answer.headers.get("Content-Encoding"), answer.read()


def main():
    site = sys.argv[1]
    with tempfile.TemporaryDirectory() as work:
        port_file = os.path.join(work, "port")
        server = subprocess.Popen([sys.executable, SERVE, site, "--port", "0", "--port-file", port_file],
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            for _ in range(100):
                if os.path.exists(port_file):
                    break
                time.sleep(0.1)
            port = int(open(port_file).read())
            total = 0
            for name in ("kinelab.js", "kinelab.wasm", "kinelab.data"):
                encoding, body = fetch(port, name)
                if encoding != "br":
                    sys.exit(f"FAIL: {name} came with Content-Encoding {encoding!r}, not br (run web/precompress.py)")
                with open(os.path.join(site, name), "rb") as built:
                    if brotli.decompress(body) != built.read():
                        sys.exit(f"FAIL: {name}'s Brotli copy does not decode to the built file: stale?")
                print(f"{name}: {len(body) / 1000:.1f} kB")
                total += len(body)
            _, page = fetch(port, "index.html")  # served as it is: count it gzipped, as most servers send it
            total += len(gzip.compress(page, 9))
        finally:
            server.terminate()
            server.wait()
    print(f"the page's transfer: {total / 1000:.1f} kB (budget {BUDGET_KB} kB)")
    if total > BUDGET_KB * 1000:
        sys.exit(f"FAIL: the page's transfer is {total / 1000:.1f} kB, over its {BUDGET_KB} kB budget")


if __name__ == "__main__":
    main()
