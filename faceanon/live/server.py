"""The ground-station HTTP server (standard library ``http.server``, one thread per client).

Routes (GET): ``/`` the ground-station page; ``/stream.mjpg`` MJPEG of anonymized frames;
``/frame.jpg`` the newest anonymized frame; ``/stats`` JSON; ``/keypoints`` ORB keypoints of the
newest anonymized frame (JSON); ``/health`` ``{"ok": ...}``.

The server is given a :class:`~faceanon.live.frames.FrameStore` and nothing else that holds
pixels: every byte of image it sends is ``AnonymizedFrame.jpeg`` from that store.

Access: on loopback without a token only requests whose ``Host`` is a loopback name are answered
(no DNS rebinding). With a token, every route but ``/health`` needs it, as ``?token=T``, header
``Authorization: Bearer T`` or ``X-Faceanon-Token: T`` (compared in constant time); otherwise 401.
Slow clients: each MJPEG client waits for a frame newer than the last one it was sent, so a slow
client skips frames and nobody else waits for it; a client that accepts nothing for
``send_timeout`` s is disconnected.
"""

from __future__ import annotations

import hmac
import ipaddress
import json
import socket
import threading
import time
from collections.abc import Callable
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from importlib import resources
from urllib.parse import parse_qs, urlsplit

from faceanon.errors import ConfigError, InputError, OutputError
from faceanon.live.frames import FrameStore

BOUNDARY = "faceanon-frame"


def parse_address(text: str, default_port: int = 8080) -> tuple[str, int]:
    """``HOST:PORT``, ``:PORT``, ``PORT``, ``HOST`` or ``[IPv6]:PORT`` -> (host, port).

    The host defaults to 127.0.0.1: listening on other interfaces must be asked for by name.
    """
    text = str(text).strip()
    host, port = "127.0.0.1", str(default_port)
    if text.startswith("["):
        end = text.find("]")
        if end < 0:
            raise ConfigError(f"--serve: bad address '{text}' (use HOST:PORT)")
        host, rest = text[1:end], text[end + 1 :]
        if rest:
            if not rest.startswith(":"):
                raise ConfigError(f"--serve: bad address '{text}' (use [IPv6]:PORT)")
            port = rest[1:]
    elif text.isdigit():
        port = text
    elif ":" in text:
        h, port = text.rsplit(":", 1)
        host = h or host
    elif text:
        host = text
    if not port.isdigit() or not 0 <= int(port) <= 65535:
        raise ConfigError(f"--serve: bad port '{port}' in '{text}'")
    return host, int(port)


def is_loopback(host: str) -> bool:
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def page_html() -> bytes:
    """The ground-station page, shipped as ``faceanon/live/static/index.html``."""
    try:
        return resources.files("faceanon.live").joinpath("static/index.html").read_bytes()
    except (FileNotFoundError, OSError) as e:  # pragma: no cover - a broken install
        raise InputError(f"the ground-station page is missing from the installed package: {e}") from e


class _Server(ThreadingHTTPServer):
    # Handler threads are joined by server_close() so shutdown is clean; each exits promptly
    # because the store wakes it (close()) and its socket is shut down.
    daemon_threads = False
    block_on_close = True
    allow_reuse_address = True
    request_queue_size = 32

    def __init__(self, address, handler, live: LiveServer) -> None:
        self.live = live
        if ":" in address[0]:
            self.address_family = socket.AF_INET6
        super().__init__(address, handler)

    def handle_error(self, request, client_address) -> None:
        # A client that vanished mid-response is routine; the library never prints tracebacks.
        self.live.handler_errors += 1


class LiveServer:
    """Serves ``store`` and ``stats()`` on ``host:port`` (port 0 = any free port, see ``.port``).

    ``stats()`` returns the JSON-able dict for ``/stats``; ``token`` (str or None) guards access.
    """

    def __init__(
        self,
        store: FrameStore,
        stats: Callable[[], dict],
        *,
        host: str = "127.0.0.1",
        port: int = 8080,
        token: str | None = None,
        send_timeout: float = 10.0,
        keypoints: int = 500,
    ) -> None:
        self.store = store
        self._stats = stats
        self._token = token.encode() if token else None
        self.send_timeout = send_timeout
        self.n_keypoints = keypoints
        self._page = page_html()
        self._clients: dict[int, dict] = {}
        self._sockets: dict[int, socket.socket] = {}
        self._lock = threading.Lock()
        self._next_id = 0
        self._stopping = threading.Event()
        self.handler_errors = 0
        try:
            self._httpd = _Server((host, port), _Handler, self)
        except OSError as e:
            raise OutputError(f"cannot listen on {host}:{port}: {e.strerror or e}") from e
        self.host = host
        self.port = int(self._httpd.server_address[1])
        self._thread: threading.Thread | None = None

    @property
    def url(self) -> str:
        host = f"[{self.host}]" if ":" in self.host else self.host
        return f"http://{host}:{self.port}/"

    def start(self) -> None:
        self._thread = threading.Thread(
            target=self._httpd.serve_forever, kwargs={"poll_interval": 0.2}, name="faceanon-live-http", daemon=True
        )
        self._thread.start()

    def stop(self) -> None:
        """Stop accepting, wake and disconnect every client, join all handler threads."""
        self._stopping.set()
        self.store.close()
        if self._thread is not None:
            self._httpd.shutdown()
            self._thread.join(5)
        with self._lock:
            socks = list(self._sockets.values())
        for s in socks:  # idle keep-alive and streaming connections: end them now
            try:
                s.shutdown(socket.SHUT_RDWR)
            except OSError:
                pass
        self._httpd.server_close()

    # -- used by the handler ----------------------------------------------------------------
    def host_allowed(self, host_header: str) -> bool:
        """On loopback without a token, only ``Host: 127.0.0.1|localhost|[::1]`` is served, so a web
        page elsewhere cannot reach the stream through DNS rebinding. A token, or an explicit
        non-loopback bind, lifts this (the token is then what protects the stream)."""
        if self._token is not None or not is_loopback(self.host):
            return True
        name = host_header.strip().lower()
        if name.startswith("["):
            name = name[1 : name.find("]")] if "]" in name else name
        elif name.count(":") == 1:
            name = name.split(":", 1)[0]
        return name in ("127.0.0.1", "localhost", "::1") or (bool(name) and name == self.host.lower())

    def authorized(self, query: dict, headers) -> bool:
        if self._token is None:
            return True
        given = (query.get("token") or [""])[0]
        auth = headers.get("Authorization", "")
        if not given and auth.lower().startswith("bearer "):
            given = auth[7:].strip()
        if not given:
            given = headers.get("X-Faceanon-Token", "")
        return hmac.compare_digest(given.encode(), self._token)

    def connection_open(self, sock: socket.socket) -> None:
        with self._lock:
            self._sockets[id(sock)] = sock

    def connection_closed(self, sock: socket.socket) -> None:
        with self._lock:
            self._sockets.pop(id(sock), None)

    def client_enter(self, addr, path: str) -> int:
        with self._lock:
            self._next_id += 1
            cid = self._next_id
            self._clients[cid] = {
                "id": cid, "addr": f"{addr[0]}:{addr[1]}", "path": path, "since": time.time(), "sent": 0, "skipped": 0
            }
        return cid

    def client_update(self, cid: int, sent: int, skipped: int) -> None:
        with self._lock:
            c = self._clients.get(cid)
            if c is not None:
                c["sent"], c["skipped"] = sent, skipped

    def client_leave(self, cid: int) -> None:
        with self._lock:
            self._clients.pop(cid, None)

    def clients(self) -> list[dict]:
        with self._lock:
            return [dict(c) for c in self._clients.values()]

    def stats(self) -> dict:
        out = dict(self._stats())
        out["clients"] = self.clients()
        out["server_time"] = time.time()
        return out

    def health(self) -> dict:
        stats = self._stats()
        return {"ok": bool(stats.get("ok", True)), "status": stats.get("source", {}).get("status")}


class _Handler(BaseHTTPRequestHandler):
    server: _Server
    protocol_version = "HTTP/1.1"
    server_version = "faceanon-live"
    sys_version = ""
    timeout = 15  # idle keep-alive connections close after this; also bounds a stalled request

    def setup(self) -> None:
        super().setup()
        self.server.live.connection_open(self.connection)

    def finish(self) -> None:
        try:
            super().finish()
        finally:
            self.server.live.connection_closed(self.connection)

    def log_message(self, format: str, *args) -> None:  # noqa: A002 - the library never prints
        pass

    def do_GET(self) -> None:  # noqa: N802 - http.server's naming
        live = self.server.live
        url = urlsplit(self.path)
        query = parse_qs(url.query)
        route = url.path
        if not live.host_allowed(self.headers.get("Host", "")):
            return self._send(HTTPStatus.FORBIDDEN, b"403 forbidden: unexpected Host header\n", "text/plain")
        if route == "/health":
            return self._json(live.health())
        if not live.authorized(query, self.headers):
            return self._send(HTTPStatus.UNAUTHORIZED, b"401 unauthorized: token required\n", "text/plain",
                              extra={"WWW-Authenticate": 'Bearer realm="faceanon"'})
        if route in ("/", "/index.html"):
            return self._send(HTTPStatus.OK, live._page, "text/html; charset=utf-8")
        if route == "/stats":
            return self._json(live.stats())
        if route == "/frame.jpg":
            frame = live.store.latest()
            if frame is None:
                return self._send(HTTPStatus.SERVICE_UNAVAILABLE, b"no frame yet\n", "text/plain")
            return self._send(HTTPStatus.OK, frame.jpeg, "image/jpeg", extra=_frame_headers(frame))
        if route == "/keypoints":
            return self._keypoints()
        if route == "/stream.mjpg":
            return self._mjpeg()
        return self._send(HTTPStatus.NOT_FOUND, b"404 not found\n", "text/plain")

    def _send(self, status: HTTPStatus, body: bytes, ctype: str, extra: dict | None = None) -> None:
        self.send_response(status)
        self.send_header("Content-Type", ctype)
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cache-Control", "no-store")
        self.send_header("X-Content-Type-Options", "nosniff")
        for k, v in (extra or {}).items():
            self.send_header(k, v)
        self.end_headers()
        self.wfile.write(body)

    def _json(self, obj: dict) -> None:
        self._send(HTTPStatus.OK, json.dumps(obj).encode(), "application/json")

    def _keypoints(self) -> None:
        live = self.server.live
        frame = live.store.latest()
        if frame is None:
            return self._json({"seq": 0, "width": 0, "height": 0, "points": []})
        kps = frame.keypoints(live.n_keypoints)
        points = [[round(k.x, 1), round(k.y, 1), round(k.size, 1), round(k.angle, 1)] for k in kps]
        self._json({"seq": frame.seq, "width": frame.width, "height": frame.height, "points": points})

    def _mjpeg(self) -> None:
        live = self.server.live
        self.connection.settimeout(live.send_timeout)
        self.send_response(HTTPStatus.OK)
        self.send_header("Content-Type", f"multipart/x-mixed-replace; boundary={BOUNDARY}")
        self.send_header("Cache-Control", "no-store")
        self.send_header("Connection", "close")
        self.end_headers()
        self.close_connection = True
        cid = live.client_enter(self.client_address, "/stream.mjpg")
        sent = skipped = 0
        last = 0
        try:
            while not live._stopping.is_set():
                frame = live.store.wait_newer(last, timeout=1.0)
                if frame is None:
                    if live.store.closed:
                        break
                    continue
                if last:
                    skipped += max(0, frame.seq - last - 1)
                    live.client_update(cid, sent, skipped)
                last = frame.seq
                head = [f"--{BOUNDARY}", "Content-Type: image/jpeg", f"Content-Length: {len(frame.jpeg)}"]
                head += [f"{k}: {v}" for k, v in _frame_headers(frame).items()]
                self.wfile.write(("\r\n".join(head) + "\r\n\r\n").encode() + frame.jpeg + b"\r\n")
                self.wfile.flush()
                sent += 1
                live.client_update(cid, sent, skipped)
        except (OSError, ValueError):  # client left, timed out, or socket shut down at stop
            pass
        finally:
            live.client_leave(cid)


def _frame_headers(frame) -> dict[str, str]:
    return {
        "X-Frame-Seq": str(frame.seq),
        "X-Frame-Read-Time": f"{frame.t_read_wall:.6f}",
        "X-Frame-Faces": str(frame.faces),
        "X-Frame-Pipeline-Ms": f"{1000 * (frame.t_done - frame.t_read):.1f}",  # read -> anonymized + encoded
    }
