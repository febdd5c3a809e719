"""Client of the aeroeld REST API (docs/service.md). Standard library only.

    from aeroel import Client
    c = Client("http://127.0.0.1:8080")
    case = c.submit(preset="free-chain", overrides={"time.t_end_s": 5})
    for event in c.events(case["id"]):          # Server-Sent Events, resumed on reconnect
        if event.name == "sample": print(event.data["t_s"], event.data["total_J"])
    series = c.series(case["id"])               # {"columns": [...], "samples": [{...}]}

The URL comes from the argument, else $AEROEL_URL, else http://127.0.0.1:8080; the token
from the argument, else $AEROELD_TOKEN.
"""

from __future__ import annotations

import http.client
import json
import os
import time
import urllib.parse
from typing import Any, Callable, Dict, Iterator, List, Optional, Union

__all__ = ["AeroelError", "Client", "Event", "FINISHED", "Json"]

FINISHED = ("succeeded", "failed", "cancelled")

# A decoded JSON answer: the service's documents are objects, lists of them, or text.
Json = Any


class AeroelError(Exception):
    """An error answer of the service: its status and problem+json body."""

    def __init__(self, status: int, problem: Union[Dict[str, Any], str]) -> None:
        self.status = status
        self.problem: Dict[str, Any] = problem if isinstance(problem, dict) else {"detail": str(problem)}
        lines = [f"{status}: {self.problem.get('detail') or self.problem.get('title', '')}"]
        for e in self.problem.get("errors", []):
            value = "" if e.get("value") is None else f" = {json.dumps(e['value'])}"
            lines.append(f"  {e.get('path')}{value}: {e.get('rule')}")
        super().__init__("\n".join(lines))


class Event:
    """One Server-Sent Event: name (status, sample, done), id (the step of a sample), data."""

    def __init__(self, name: str, event_id: Optional[str], data: Json) -> None:
        self.name, self.id, self.data = name, event_id, data

    def __repr__(self) -> str:
        return f"Event({self.name!r}, {self.id!r})"


class Client:
    def __init__(self, url: Optional[str] = None, token: Optional[str] = None,
                 timeout: float = 60) -> None:
        url = url or os.environ.get("AEROEL_URL") or "http://127.0.0.1:8080"
        parts = urllib.parse.urlsplit(url)
        if parts.scheme != "http" or not parts.hostname:
            raise ValueError(f"{url}: only http:// URLs are supported")
        self.host: str = parts.hostname
        self.port: int = parts.port or 80
        self.token = token if token is not None else os.environ.get("AEROELD_TOKEN")
        self.timeout = timeout

    # -------------------------------------------------------------- plumbing

    def _connection(self, timeout: Optional[float] = None) -> http.client.HTTPConnection:
        return http.client.HTTPConnection(self.host, self.port, timeout=timeout or self.timeout)

    def _headers(self, extra: Optional[Dict[str, str]] = None) -> Dict[str, str]:
        headers = {"Accept": "application/json"}
        if self.token:
            headers["Authorization"] = f"Bearer {self.token}"
        headers.update(extra or {})
        return headers

    def request(self, method: str, path: str, body: Any = None, raw: bool = False) -> Json:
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

    def submit(self, case: Optional[Dict[str, Any]] = None, preset: Optional[str] = None,
               overrides: Optional[Dict[str, Any]] = None) -> Dict[str, Any]:
        """Queue a case document, or a preset with {"path": value} overrides."""
        if (case is None) == (preset is None):
            raise ValueError("submit needs exactly one of case and preset")
        body = case if case is not None else {"preset": preset, "overrides": overrides or {}}
        return self.request("POST", "/v1/cases", body)

    def case(self, case_id: int) -> Dict[str, Any]:
        return self.request("GET", f"/v1/cases/{case_id}")

    def cases(self, status: Optional[str] = None, limit: int = 50,
              parent: Optional[int] = None) -> List[Dict[str, Any]]:
        """The newest cases first; parent= lists the Mach points of a boundary."""
        pairs = (("status", status), ("parent", parent), ("limit", limit))
        query = urllib.parse.urlencode({k: v for k, v in pairs if v is not None})
        return self.request("GET", f"/v1/cases?{query}")["cases"]

    def cancel(self, case_id: int) -> Dict[str, Any]:
        return self.request("DELETE", f"/v1/cases/{case_id}")

    def results(self, case_id: int) -> Dict[str, Any]:
        return self.request("GET", f"/v1/cases/{case_id}/results")

    def series(self, case_id: int, since: Optional[int] = None, csv: bool = False) -> Json:
        """Every stored row after `since`: CSV text, or {"columns", "samples"} gathered from
        the service's pages (at most 5000 rows each)."""
        query: Dict[str, Union[str, int]] = {"format": "csv" if csv else "json"}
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

    def file(self, case_id: int, name: str) -> str:
        return self.request("GET", f"/v1/cases/{case_id}/files/{urllib.parse.quote(name)}", raw=True)

    def presets(self) -> List[str]:
        return self.request("GET", "/v1/presets")["presets"]

    def wait(self, case_id: int, on_progress: Optional[Callable[[Dict[str, Any]], None]] = None,
             poll_s: float = 0.2, timeout_s: Optional[float] = None) -> Dict[str, Any]:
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

    def events(self, case_id: int, last_event_id: Union[int, str, None] = None,
               reconnect: bool = True) -> Iterator[Event]:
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
                name: Optional[str] = None
                event_id: Optional[str] = None
                data: List[str] = []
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
