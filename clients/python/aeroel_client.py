#!/usr/bin/env python3
"""Client of the aeroeld REST API (docs/service.md). Standard library only.

As a module:

    from aeroel_client import Client
    c = Client("http://127.0.0.1:8080")
    case = c.submit(preset="free-chain", overrides={"time.t_end_s": 5})
    for event in c.events(case["id"]):          # Server-Sent Events, resumed on reconnect
        if event.name == "sample": print(event.data["t_s"], event.data["total_J"])
    series = c.series(case["id"])               # {"columns": [...], "samples": [{...}]}

As a command (python3 aeroel_client.py --help):

    aeroel_client.py submit --preset free-chain --set time.t_end_s=5 --wait
    aeroel_client.py watch 3          # print the samples as they are computed
    aeroel_client.py series 3 --csv   # exactly the series.csv of `aeroel run`
    aeroel_client.py plot 3 --out plot.png   # needs matplotlib

The URL comes from --url, else $AEROEL_URL, else http://127.0.0.1:8080; the token from
--token, else $AEROELD_TOKEN.
"""

import argparse
import http.client
import json
import os
import sys
import time
import urllib.parse

FINISHED = ("succeeded", "failed", "cancelled")


class AeroelError(Exception):
    """An error answer of the service: its status and problem+json body."""

    def __init__(self, status, problem):
        self.status = status
        self.problem = problem if isinstance(problem, dict) else {"detail": str(problem)}
        lines = [f"{status}: {self.problem.get('detail') or self.problem.get('title', '')}"]
        for e in self.problem.get("errors", []):
            value = "" if e.get("value") is None else f" = {json.dumps(e['value'])}"
            lines.append(f"  {e.get('path')}{value}: {e.get('rule')}")
        super().__init__("\n".join(lines))


class Event:
    """One Server-Sent Event: name (status, sample, done), id (the step of a sample), data."""

    def __init__(self, name, event_id, data):
        self.name, self.id, self.data = name, event_id, data

    def __repr__(self):
        return f"Event({self.name!r}, {self.id!r})"


class Client:
    def __init__(self, url=None, token=None, timeout=60):
        url = url or os.environ.get("AEROEL_URL") or "http://127.0.0.1:8080"
        parts = urllib.parse.urlsplit(url)
        if parts.scheme != "http":
            raise ValueError(f"{url}: only http:// URLs are supported")
        self.host, self.port = parts.hostname, parts.port or 80
        self.token = token if token is not None else os.environ.get("AEROELD_TOKEN")
        self.timeout = timeout

    # -------------------------------------------------------------- plumbing

    def _connection(self, timeout=None):
        return http.client.HTTPConnection(self.host, self.port, timeout=timeout or self.timeout)

    def _headers(self, extra=None):
        headers = {"Accept": "application/json"}
        if self.token:
            headers["Authorization"] = f"Bearer {self.token}"
        headers.update(extra or {})
        return headers

    def request(self, method, path, body=None, raw=False):
        """The decoded answer (JSON, or text when raw); AeroelError for a 4xx/5xx."""
        connection = self._connection()
        try:
            data = None if body is None else (body if isinstance(body, (bytes, str)) else json.dumps(body))
            headers = self._headers({"Content-Type": "application/json"} if data is not None else None)
            connection.request(method, path, body=data, headers=headers)
            response = connection.getresponse()
            text = response.read().decode("utf-8")
        finally:
            connection.close()
        if response.status >= 400:
            try:
                problem = json.loads(text)
            except ValueError:
                problem = text
            raise AeroelError(response.status, problem)
        if raw or not text:
            return text
        return json.loads(text)

    # -------------------------------------------------------------- the API

    def submit(self, case=None, preset=None, overrides=None):
        """Queue a case document, or a preset with {"path": value} overrides."""
        if (case is None) == (preset is None):
            raise ValueError("submit needs exactly one of case and preset")
        body = case if case is not None else {"preset": preset, "overrides": overrides or {}}
        return self.request("POST", "/v1/cases", body)

    def case(self, case_id):
        return self.request("GET", f"/v1/cases/{case_id}")

    def cases(self, status=None, limit=50):
        query = urllib.parse.urlencode({k: v for k, v in (("status", status), ("limit", limit)) if v})
        return self.request("GET", f"/v1/cases?{query}")["cases"]

    def cancel(self, case_id):
        return self.request("DELETE", f"/v1/cases/{case_id}")

    def results(self, case_id):
        return self.request("GET", f"/v1/cases/{case_id}/results")

    def series(self, case_id, since=None, csv=False):
        """Every stored row after `since`: CSV text, or {"columns", "samples"} gathered from
        the service's pages (at most 5000 rows each)."""
        query = {"format": "csv" if csv else "json"}
        if since is not None:
            query["since"] = since
        if csv:
            return self.request("GET", f"/v1/cases/{case_id}/series?{urllib.parse.urlencode(query)}", raw=True)
        page = self.request("GET", f"/v1/cases/{case_id}/series?{urllib.parse.urlencode(query)}")
        samples = page["samples"]
        while page.get("next_since") is not None:
            query["since"] = page["next_since"]
            page = self.request("GET", f"/v1/cases/{case_id}/series?{urllib.parse.urlencode(query)}")
            samples.extend(page["samples"])
        page["samples"] = samples
        return page

    def file(self, case_id, name):
        return self.request("GET", f"/v1/cases/{case_id}/files/{urllib.parse.quote(name)}", raw=True)

    def presets(self):
        return self.request("GET", "/v1/presets")["presets"]

    def wait(self, case_id, on_progress=None, poll_s=0.2, timeout_s=None):
        """Polls until the case ends; on_progress(case) after every poll. The final case."""
        start = time.monotonic()
        while True:
            c = self.case(case_id)
            if on_progress:
                on_progress(c)
            if c["status"] in FINISHED:
                return c
            if timeout_s is not None and time.monotonic() - start > timeout_s:
                raise TimeoutError(f"case {case_id} still {c['status']} after {timeout_s} s")
            time.sleep(poll_s)

    def events(self, case_id, last_event_id=None, reconnect=True):
        """Yields the case's events until `done`. A dropped connection is resumed with
        Last-Event-ID, so every sample comes exactly once, in order."""
        while True:
            connection = self._connection()
            extra = {"Accept": "text/event-stream"}
            if last_event_id is not None:
                extra["Last-Event-ID"] = str(last_event_id)
            try:
                connection.request("GET", f"/v1/cases/{case_id}/events", headers=self._headers(extra))
                response = connection.getresponse()
                if response.status >= 400:
                    text = response.read().decode("utf-8")
                    raise AeroelError(response.status, json.loads(text) if text else {})
                name, event_id, data = None, None, []
                for raw in response:
                    line = raw.decode("utf-8").rstrip("\r\n")
                    if line == "":
                        if name or data:
                            payload = json.loads("\n".join(data)) if data else None
                            if event_id is not None:
                                last_event_id = event_id
                            yield Event(name or "message", event_id, payload)
                            if name == "done":
                                return
                        name, event_id, data = None, None, []
                    elif line.startswith(":"):
                        continue
                    else:
                        field, _, value = line.partition(":")
                        value = value[1:] if value.startswith(" ") else value
                        if field == "event":
                            name = value
                        elif field == "id":
                            event_id = value
                        elif field == "data":
                            data.append(value)
            except (ConnectionError, http.client.HTTPException, OSError):
                if not reconnect:
                    raise
                time.sleep(0.5)
                continue
            finally:
                connection.close()
            if not reconnect:
                return


# ------------------------------------------------------------------ command line

def _assignments(pairs):
    """path=value pairs; the value is JSON when it parses, a string otherwise (as aeroel --set)."""
    overrides = {}
    for pair in pairs or []:
        path, eq, value = pair.partition("=")
        if not eq:
            raise SystemExit(f"--set {pair}: needs path=value")
        try:
            overrides[path] = json.loads(value)
        except ValueError:
            overrides[path] = value
    return overrides


def _progress_line(c):
    sys.stderr.write(f"\rcase {c['id']} {c['status']:<9} {100 * c['progress']:5.1f}%")
    if c["status"] in FINISHED:
        sys.stderr.write("\n")
    sys.stderr.flush()


def _plot(client, case_id, out):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise SystemExit("plot needs matplotlib (apt-get install python3-matplotlib)")
    series = client.series(case_id)
    columns = series["columns"]
    x = next((c for c in ("t_s", "t") if c in columns), "step")
    wanted = [c for c in ("alpha_deg", "alpha", "cl", "cm") if c in columns] or \
             [c for c in ("total_J", "energy_error_J") if c in columns]
    fig, axes = plt.subplots(len(wanted), 1, sharex=True, figsize=(7, 2.5 * len(wanted)), squeeze=False)
    for ax, column in zip(axes[:, 0], wanted):
        ax.plot([s[x] for s in series["samples"]], [s[column] for s in series["samples"]])
        ax.set_ylabel(column)
    axes[-1, 0].set_xlabel(x)
    fig.tight_layout()
    fig.savefig(out)
    print(out)


def main(argv=None):
    parser = argparse.ArgumentParser(description="Client of the aeroeld service.")
    parser.add_argument("--url", help="service URL (default $AEROEL_URL or http://127.0.0.1:8080)")
    parser.add_argument("--token", help="bearer token (default $AEROELD_TOKEN)")
    sub = parser.add_subparsers(dest="command", required=True)
    s = sub.add_parser("submit", help="queue a preset or a case file")
    group = s.add_mutually_exclusive_group(required=True)
    group.add_argument("--preset")
    group.add_argument("--file", help="a case document (JSON)")
    s.add_argument("--set", action="append", metavar="PATH=VALUE", help="override, with --preset")
    s.add_argument("--wait", action="store_true", help="wait for the end, showing progress")
    for name, text in (("case", "show a case"), ("watch", "stream a case's samples"),
                       ("results", "print summary.json"), ("cancel", "cancel a case")):
        sub.add_parser(name, help=text).add_argument("id", type=int)
    se = sub.add_parser("series", help="print the series")
    se.add_argument("id", type=int)
    se.add_argument("--csv", action="store_true")
    se.add_argument("--since", type=int)
    p = sub.add_parser("plot", help="plot the series (matplotlib)")
    p.add_argument("id", type=int)
    p.add_argument("--out", default="aeroel-plot.png")
    sub.add_parser("list", help="list cases")
    args = parser.parse_args(argv)
    client = Client(args.url, args.token)
    try:
        if args.command == "submit":
            if args.file:
                with open(args.file, encoding="utf-8") as f:
                    c = client.submit(case=json.load(f))
            else:
                c = client.submit(preset=args.preset, overrides=_assignments(args.set))
            if args.wait:
                c = client.wait(c["id"], on_progress=_progress_line)
            print(json.dumps(c, indent=2))
            return 0 if c["status"] in ("queued", "running", "succeeded") else 3
        if args.command == "case":
            print(json.dumps(client.case(args.id), indent=2))
        elif args.command == "list":
            for c in client.cases():
                print(f"{c['id']:>6}  {c['status']:<9} {100 * c['progress']:5.1f}%  {c['kind']:<10} {c['name']}")
        elif args.command == "watch":
            columns = None
            for e in client.events(args.id):
                if e.name == "sample":
                    if columns is None:
                        columns = list(e.data)
                        print(",".join(columns))
                    print(",".join(str(e.data[k]) for k in columns), flush=True)
                elif e.name in ("status", "done"):
                    print(f"# {e.name}: {e.data.get('status')}", file=sys.stderr, flush=True)
        elif args.command == "results":
            print(json.dumps(client.results(args.id), indent=2))
        elif args.command == "series":
            out = client.series(args.id, since=args.since, csv=args.csv)
            sys.stdout.write(out if args.csv else json.dumps(out) + "\n")
        elif args.command == "cancel":
            print(json.dumps(client.cancel(args.id), indent=2))
        elif args.command == "plot":
            _plot(client, args.id, args.out)
    except AeroelError as e:
        print(f"aeroel_client: {e}", file=sys.stderr)
        return 2
    except (ConnectionError, OSError) as e:
        print(f"aeroel_client: cannot reach {client.host}:{client.port}: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
