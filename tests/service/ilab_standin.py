"""A stand-in ilab-x platform (test helper): a threaded http.server on a random port.

It checks every signature (MD5 of value + appid + secret, upper-case hex) and every access token,
keeps the refresh budget (two refreshes of a login's token, none of a refreshed one), answers the
scripted failures of an endpoint first (``fail["data_upload"] = ["code", 500]``) and records what it got.
"""
from __future__ import annotations

import hashlib
import json
import threading
import time
from email.parser import BytesParser
from email.policy import HTTP
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from urllib.parse import parse_qs, urlsplit

APPID = "100400"
SECRET = "s3cr3t-not-for-logs"


def sign(value: str, appid: str = APPID, secret: str = SECRET) -> str:
    return hashlib.md5((value + appid + secret).encode()).hexdigest().upper()


class Platform:
    def __init__(self, lifetime_ms: int = 24 * 3600 * 1000) -> None:
        self.tickets: dict[str, tuple[str, str]] = {}  # ticket -> (un, dis)
        self.tokens: dict[str, dict] = {}  # access token -> {"un", "login", "refreshed", "expires"}
        self.refreshes: dict[str, int] = {}  # login token -> refreshes used
        self.fail: dict[str, list] = {}  # endpoint -> failures to answer first: "code" or an HTTP status
        self.calls: list[dict] = []  # every request: endpoint, query, json / form, answer
        self.lifetime_ms = lifetime_ms
        self._n = 0
        self._lock = threading.Lock()
        self._server = ThreadingHTTPServer(("127.0.0.1", 0), self._handler())
        self.url = f"http://127.0.0.1:{self._server.server_address[1]}"
        self._thread = threading.Thread(target=self._server.serve_forever, daemon=True)

    def __enter__(self) -> "Platform":
        self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self._server.shutdown()
        self._server.server_close()

    def calls_to(self, endpoint: str) -> list[dict]:
        return [c for c in self.calls if c["endpoint"] == endpoint]

    def _token(self, un: str, login: str | None) -> dict:
        self._n += 1
        token = f"tok-{self._n}"
        now = int(time.time() * 1000)
        self.tokens[token] = {"un": un, "login": login, "expires": now + self.lifetime_ms}
        return {"code": 0, "msg": "ok", "access_token": token, "create_time": now, "expires_time": now + self.lifetime_ms}

    def answer(self, endpoint: str, q: dict, payload) -> tuple[int, dict]:
        with self._lock:
            script = self.fail.get(endpoint) or []
            if script:
                f = script.pop(0)
                return (200, {"code": 7, "msg": "scripted failure"}) if f == "code" else (f, {"error": f})
            if endpoint == "token":
                ticket = q.get("ticket", "")
                if q.get("appid") != APPID or q.get("signature") != sign(ticket):
                    return 200, {"code": 2, "msg": "signature"}
                if ticket not in self.tickets:
                    return 200, {"code": 3, "msg": "unknown ticket"}
                un, dis = self.tickets.pop(ticket)  # a ticket is used once
                return 200, {**self._token(un, None), "un": un, "dis": dis}
            if endpoint == "token/refresh":
                token = q.get("access_token", "")
                if q.get("appid") != APPID or q.get("signature") != sign(token):
                    return 200, {"code": 2, "msg": "signature"}
                info = self.tokens.get(token)
                if info is None or info["login"] is not None:
                    return 200, {"code": 4, "msg": "a refreshed token cannot be refreshed"}
                if self.refreshes.get(token, 0) >= 2:
                    return 200, {"code": 5, "msg": "refresh budget used"}
                self.refreshes[token] = self.refreshes.get(token, 0) + 1
                return 200, self._token(info["un"], token)
            info = self.tokens.get(q.get("access_token", ""))
            if info is None or info["expires"] < time.time() * 1000:
                return 200, {"code": 6, "msg": "access token"}
            return 200, {"code": 0, "msg": "ok"}

    def _handler(self):
        platform = self

        class Handler(BaseHTTPRequestHandler):
            def log_message(self, *args):  # quiet
                pass

            def _do(self):
                parts = urlsplit(self.path)
                q = {k: v[0] for k, v in parse_qs(parts.query).items()}
                endpoint = parts.path.removeprefix("/open/api/v2/")
                raw = self.rfile.read(int(self.headers.get("Content-Length") or 0))
                ctype = self.headers.get("Content-Type", "")
                payload = None
                if ctype.startswith("application/json"):
                    payload = json.loads(raw)
                elif ctype.startswith("multipart/form-data"):
                    msg = BytesParser(policy=HTTP).parsebytes(b"Content-Type: " + ctype.encode() + b"\r\n\r\n" + raw)
                    payload = {}
                    for part in msg.iter_parts():
                        name = part.get_param("name", header="content-disposition")
                        payload[name] = {"filename": part.get_filename(), "type": part.get_content_type(),
                                         "content": part.get_payload(decode=True)}
                status, body = platform.answer(endpoint, q, payload)
                platform.calls.append({"endpoint": endpoint, "method": self.command, "query": q, "body": payload,
                                       "status": status, "answer": body, "at": time.time()})
                data = json.dumps(body).encode()
                self.send_response(status)
                self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(len(data)))
                self.end_headers()
                self.wfile.write(data)

            do_GET = do_POST = _do

        return Handler
