#!/usr/bin/env python3
"""Serves the page's folder (build-web/site) on 127.0.0.1, for a quick look and for the browser tests.

Any static file server will do: the page needs no special headers (it uses no threads, so no
COOP/COEP; see web/README.md). This one adds the .wasm type, so that browsers compile the module
while it downloads, and sends a file's Brotli copy (FILE.br, web/precompress.py) to a browser
that accepts it, as nginx's brotli_static does.
Usage: web/serve.py FOLDER [--port N (0: any free one)] [--port-file FILE]
"""
import argparse
import functools
import http.server
import os
import sys


class PageHandler(http.server.SimpleHTTPRequestHandler):
    """A static file server that sends FILE.br, with Content-Encoding: br, where it may."""

    def send_head(self):
        path = self.translate_path(self.path)
        packed = path + ".br"
        accepts = "br" in [part.split(";")[0].strip() for part in self.headers.get("Accept-Encoding", "").split(",")]
        fresh = os.path.isfile(path) and os.path.isfile(packed) and os.path.getmtime(packed) >= os.path.getmtime(path)
        if not (accepts and fresh):  # a copy older than its file is not the file any more
            return super().send_head()
        source = open(packed, "rb")
        self.send_response(200)
        self.send_header("Content-Type", self.guess_type(path))
        self.send_header("Content-Encoding", "br")
        self.send_header("Vary", "Accept-Encoding")
        self.send_header("Content-Length", str(os.fstat(source.fileno()).st_size))
        self.end_headers()
        return source


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder")
    parser.add_argument("--port", type=int, default=8000)
    parser.add_argument("--port-file", help="write the port here once listening (for tests)")
    args = parser.parse_args()
    if not os.path.isfile(os.path.join(args.folder, "index.html")):
        sys.exit(f"serve.py: {args.folder} has no index.html: build the page first (./setup.sh web)")
    handler = functools.partial(PageHandler, directory=args.folder)
    PageHandler.extensions_map[".wasm"] = "application/wasm"
    server = http.server.ThreadingHTTPServer(("127.0.0.1", args.port), handler)
    port = server.server_address[1]
    if args.port_file:  # written whole, then renamed: a reader never sees half a number
        with open(args.port_file + ".tmp", "w") as out:
            out.write(f"{port}\n")
        os.replace(args.port_file + ".tmp", args.port_file)
    print(f"Kinelab's page: http://127.0.0.1:{port}/ (Ctrl+C stops)", flush=True)
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass


if __name__ == "__main__":
    main()
