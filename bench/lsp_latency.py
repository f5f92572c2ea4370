#!/usr/bin/env python3
"""End-to-end diagnostics latency of `mdesc lsp`: a real process on pipes, as an editor.

Opens DOMAIN, then RUNS times sends one keystroke (a ';' typed at the start of line 0, then
deleted) as an incremental didChange and waits for the publishDiagnostics of that version.
The time includes the debounce (--debounce-ms), the pipes and JSON both ways. Prints p50,
p99 and the maximum in milliseconds.

Usage: lsp_latency.py MDESC DOMAIN [--runs 200] [--debounce-ms 5]
"""

import argparse
import json
import subprocess
import time


def frame(message):
    body = json.dumps(message).encode()
    return b"Content-Length: %d\r\n\r\n" % len(body) + body


def read_message(stream):
    length = None
    while True:
        line = stream.readline()
        if not line:
            raise EOFError("the server closed its output")
        if line in (b"\r\n", b"\n"):
            break
        name, _, value = line.decode().partition(":")
        if name.lower() == "content-length":
            length = int(value)
    return json.loads(stream.read(length))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mdesc")
    ap.add_argument("domain")
    ap.add_argument("--runs", type=int, default=200)
    ap.add_argument("--debounce-ms", type=int, default=5)
    args = ap.parse_args()
    with open(args.domain, encoding="utf-8") as f:
        text = f.read()
    uri = "file:///bench/latency.pddl"
    server = subprocess.Popen([args.mdesc, "lsp", "--debounce-ms", str(args.debounce_ms)],
                              stdin=subprocess.PIPE, stdout=subprocess.PIPE)

    def send(message):
        server.stdin.write(frame(message))
        server.stdin.flush()

    def wait_for_version(version):
        while True:
            m = read_message(server.stdout)
            if (m.get("method") == "textDocument/publishDiagnostics"
                    and m["params"].get("version") == version):
                return m["params"]["diagnostics"]

    send({"jsonrpc": "2.0", "id": 1, "method": "initialize", "params": {"capabilities": {}}})
    send({"jsonrpc": "2.0", "method": "initialized", "params": {}})
    send({"jsonrpc": "2.0", "method": "textDocument/didOpen",
          "params": {"textDocument": {"uri": uri, "languageId": "pddl", "version": 1,
                                      "text": text}}})
    wait_for_version(1)
    start = {"line": 0, "character": 0}
    times = []
    for version in range(2, args.runs + 2):
        typed = version % 2 == 0
        change = ({"range": {"start": start, "end": start}, "text": ";"} if typed else
                  {"range": {"start": start, "end": {"line": 0, "character": 1}}, "text": ""})
        t0 = time.perf_counter()
        send({"jsonrpc": "2.0", "method": "textDocument/didChange",
              "params": {"textDocument": {"uri": uri, "version": version},
                         "contentChanges": [change]}})
        wait_for_version(version)
        times.append((time.perf_counter() - t0) * 1e3)
    send({"jsonrpc": "2.0", "id": 2, "method": "shutdown"})
    send({"jsonrpc": "2.0", "method": "exit"})
    server.wait(timeout=10)
    times.sort()
    pick = lambda p: times[min(len(times) - 1, int(p * len(times)))]
    print(f"end to end ({len(text)} bytes, --debounce-ms {args.debounce_ms}, {len(times)} edits): "
          f"p50 {pick(0.5):.2f} ms, p99 {pick(0.99):.2f} ms, max {times[-1]:.2f} ms")


if __name__ == "__main__":
    main()
