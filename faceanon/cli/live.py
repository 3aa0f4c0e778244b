"""``faceanon live SOURCE --serve HOST:PORT``: anonymize a live source and serve a ground station."""

from __future__ import annotations

import os
import signal
import time

import click

from faceanon.cli.common import user_errors

MODES = ("auto", "synth", "blur", "mosaic", "solid")


@click.command("live")
@click.argument("source")
@click.option(
    "--serve",
    "address",
    default="127.0.0.1:8080",
    show_default=True,
    metavar="HOST:PORT",
    help="Where to listen. Only loopback unless a host such as 0.0.0.0 is given explicitly.",
)
@click.option(
    "--token",
    envvar="FACEANON_LIVE_TOKEN",
    default=None,
    help="Access token (also $FACEANON_LIVE_TOKEN); clients pass ?token=T or 'Authorization: Bearer T'.",
)
@click.option("--insecure", is_flag=True,
              help="Allow --serve on a non-loopback address without --token (anyone reaching the port sees the video).")
@click.option("--record", type=click.Path(dir_okay=False), default=None, help="Also record the anonymized stream.")
@click.option("--record-fps", type=float, default=None,
              help="Frame rate of the recording (default: the source's). The newest anonymized frame is "
                   "repeated while the anonymizer is slower, so the file plays in real time.")
@click.option("--overwrite", is_flag=True, help="Replace the --record file if it exists.")
@click.option("--mode", type=click.Choice(MODES), default="auto", show_default=True, help="How faces are replaced.")
@click.option("--device", type=click.Choice(("auto", "cpu", "cuda")), default="auto", show_default=True)
@click.option("--threshold", type=float, default=0.5, show_default=True, help="Face detection threshold.")
@click.option("--mask-scale", type=float, default=1.3, show_default=True, help="Region size relative to the face box.")
@click.option("--detect-size", type=int, default=None,
              help="Detect on the frame downscaled to this longer side (px): smaller is faster.")
@click.option("--tile", type=click.Choice(("auto", "on", "off")), default="auto", show_default=True,
              help="Detect on overlapping tiles too, to find small (distant) faces; 'off' is faster.")
@click.option("--r-thr", type=float, default=None, help="R_thr: face/crop ratio where repeated detection stops.")
@click.option("--loop", is_flag=True, help="Replay a file SOURCE forever.")
@click.option("--exit-at-end", is_flag=True, help="Quit when a file SOURCE has ended (default: keep serving).")
@click.option("--jpeg-quality", type=click.IntRange(10, 100), default=80, show_default=True)
@click.option("--seed", type=int, default=0, show_default=True, help="Seed of the synthesized faces.")
@click.option("--topic", default=None, metavar="TOPIC",
              help="A ROS bag SOURCE: the image topic to play (default: the first image topic).")
@user_errors
def live(
    source: str,
    address: str,
    token: str | None,
    insecure: bool,
    record: str | None,
    record_fps: float | None,
    overwrite: bool,
    mode: str,
    device: str,
    threshold: float,
    mask_scale: float,
    detect_size: int | None,
    tile: str,
    r_thr: float | None,
    loop: bool,
    exit_at_end: bool,
    jpeg_quality: int,
    seed: int,
    topic: str | None = None,
) -> None:
    """Anonymize SOURCE live and serve it to a ground-station web page.

    SOURCE is a camera (cam:0, /dev/video0), an rtsp:// or http:// URL, a ROS bag (--topic) or a video file (played at
    its own frame rate). Only the newest frame is ever anonymized, so latency does not build up.
    No frame leaves the process before it was anonymized.

    \b
    faceanon live cam:0                         page at http://127.0.0.1:8080/
    faceanon live rtsp://drone/stream --serve 0.0.0.0:8080 --token s3cret --record patrol.mp4
    faceanon live clip.mp4 --loop --mode blur
    faceanon live flight.bag --topic /camera/image_raw   a recorded ROS bag at its recorded rate
    """
    from faceanon.errors import ConfigError, InputError, OutputError
    from faceanon.live import LiveSession, is_live_spec, parse_address
    from faceanon.live.server import is_loopback

    host, port = parse_address(address)
    if not is_live_spec(source) and not os.path.exists(source.removeprefix("file://")):
        raise InputError(f"input {source}: no such file")  # before the seconds it takes to load models
    from faceanon.media import rosbag

    if not is_live_spec(source) and not rosbag.is_bag(source):
        from faceanon.media import open_source

        with open_source(source.removeprefix("file://")):  # a corrupt file: its one line, before torch loads
            pass
    if record:
        from faceanon.media import check_output

        check_output(record, [source])
        if os.path.exists(record) and not overwrite:
            raise OutputError(f"{record} already exists (use --overwrite to replace it)")
    if not is_loopback(host) and not token:
        if not insecure:
            raise ConfigError(f"--serve {host}: serving beyond this machine needs --token T (or $FACEANON_LIVE_TOKEN); "
                              "--insecure serves without one, to anyone who can reach the port")
        click.echo(
            f"faceanon: warning: serving on {host} without --token (--insecure): anyone who can reach this port "
            "sees the video",
            err=True,
        )
    bag = {}
    if rosbag.is_bag(source):
        # A recorded flight: frames of one image topic, each when its timestamp is due (the bag
        # source paces itself by the recorded timestamps, so the reader does not pace again).
        rosbag.BagSource(source, topic).close()  # a bad bag or topic fails now, in one line
        bag = {"open_source": lambda spec: rosbag.BagSource(spec, topic), "pace": False}

    from faceanon.pipeline import load_anonymizer

    kw = {} if r_thr is None else {"r_thr": r_thr}
    anonymizer = load_anonymizer(
        mode, device=device, threshold=threshold, mask_scale=mask_scale, detect_size=detect_size, tile=tile,
        seed=seed, **kw
    )
    session = LiveSession(
        source, anonymizer, host=host, port=port, token=token, record=record, record_fps=record_fps, loop=loop,
        jpeg_quality=jpeg_quality, **bag,
    )
    # SIGTERM / SIGHUP (systemd, docker stop, a closed terminal) shut down as cleanly as Ctrl-C:
    # user_errors makes them raise Terminated, a KeyboardInterrupt.
    interrupted: KeyboardInterrupt | None = None
    try:
        session.start()
        # The token is not printed: stderr ends up in logs and terminal scrollback.
        hint = "  (add ?token=… to the URL)" if token else ""
        click.echo(f"faceanon: live [{anonymizer.mode}] {source} -> {session.url}{hint}  (Ctrl-C to stop)", err=True)
        _watch(session, exit_at_end)
    except KeyboardInterrupt as e:
        interrupted = e
        click.echo("faceanon: stopping (finalizing recording, closing clients)", err=True)
    finally:
        # A second Ctrl-C must not cut the clean shutdown short (every join in stop() is bounded).
        sigint = signal.signal(signal.SIGINT, signal.SIG_IGN)
        try:
            session.stop()
        finally:
            signal.signal(signal.SIGINT, sigint)
    if session.recorder is not None:
        rec = session.recorder.stats()
        if rec["state"] == "failed":
            raise OutputError(f"recording {record} failed: {rec['error']}")
        click.echo(f"faceanon: recorded {rec['frames']} frames to {record}", err=True)
    if interrupted is not None:
        raise interrupted  # user_errors: exit 130 (128 + the signal), like every other command


def _watch(session, exit_at_end: bool) -> None:
    """Echo source status changes to stderr until Ctrl-C (or the file's end with --exit-at-end)."""
    last = None
    ended_told = False
    while True:
        finished = session.wait_finished(0.5)
        s = session.reader.stats()
        state = (s["status"], s["message"])
        if state != last and (last is not None or s["status"] != "live"):
            msg = f" ({s['message']})" if s["message"] else ""
            click.echo(f"faceanon: source {s['status']}{msg}", err=True)
        last = state
        if finished:
            if exit_at_end:
                return
            if not ended_told:
                click.echo("faceanon: source ended; still serving the last frame (Ctrl-C to stop)", err=True)
                ended_told = True
            time.sleep(0.5)
