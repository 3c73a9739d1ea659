#!/usr/bin/env python3
"""Writes FILE.br beside the page's large files, kinelab.js, .wasm and .data (Brotli at its best,
for servers that send a precompressed file to browsers that accept it: web/serve.py, nginx's
brotli_static, ...) and prints their transfer size, Brotli and gzip -9. (index.html, 6 kB, is
left to the server: it is configured, not built, and its copy could fall behind it.)
Usage: web/precompress.py SITE_FOLDER
"""
import gzip
import os
import sys

import brotli  # Debian's python3-brotli

FILES = ("kinelab.js", "kinelab.wasm", "kinelab.data")


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__.strip().splitlines()[-1])
    site = sys.argv[1]
    total_br = total_gz = 0
    for name in FILES:
        path = os.path.join(site, name)
        try:
            with open(path, "rb") as source:
                data = source.read()
        except OSError as error:
            sys.exit(f"precompress.py: {path}: {error.strerror}: build the page first")
        packed = brotli.compress(data, quality=11)
        with open(path + ".br.tmp", "wb") as out:  # written whole, then renamed
            out.write(packed)
        os.replace(path + ".br.tmp", path + ".br")
        total_br += len(packed)
        total_gz += len(gzip.compress(data, 9))
    print(f"the page's files: {total_br / 1000:.0f} kB with Brotli, {total_gz / 1000:.0f} kB with gzip -9")


if __name__ == "__main__":
    main()
