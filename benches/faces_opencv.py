#!/usr/bin/env python3
"""OpenCV side of `cargo bench --bench faces`: writes the 640x480 benchmark frames (PNG, made
from scikit-image's public-domain pictures) into DIR and times CascadeClassifier.detectMultiScale
on them with the given parameters, all threads and one thread (wall-clock frames per second,
and for one thread also frames per CPU-second, which a busy machine does not distort).
Prints one JSON line.

Usage: python3 benches/faces_opencv.py DIR [--scale-factor 1.1] [--min-neighbors 3]
       [--min-size 30] [--seconds 3]
Without an OpenCV that has CascadeClassifier it still writes the frames and prints
{"opencv": null}.
"""
import argparse
import json
import os
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CASCADE = os.path.join(ROOT, "src", "sensors", "face", "haarcascade_frontalface_default.xml")


def frames(out):
    import numpy as np
    from PIL import Image
    import skimage.data as data

    pics = []
    for name in ("astronaut", "camera", "coffee", "chelsea", "rocket"):
        a = getattr(data, name)()
        if a.ndim == 2:
            a = np.stack([a] * 3, axis=-1)
        pics.append((name, Image.fromarray(a[..., :3]).resize((640, 480), Image.BILINEAR)))
    paths = []
    for name, im in pics:
        p = os.path.join(out, f"{name}_640x480.png")
        im.save(p)
        paths.append(p)
    return paths


def bench(clf, imgs, args, threads):
    import cv2

    cv2.setNumThreads(threads)
    n, start, cpu = 0, time.perf_counter(), time.process_time()
    while True:
        for im in imgs:
            clf.detectMultiScale(im, scaleFactor=args.scale_factor, minNeighbors=args.min_neighbors,
                                 minSize=(args.min_size, args.min_size))
            n += 1
        el = time.perf_counter() - start
        if el >= args.seconds:
            return n / el, n / max(time.process_time() - cpu, 1e-9)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dir")
    ap.add_argument("--scale-factor", type=float, default=1.1)
    ap.add_argument("--min-neighbors", type=int, default=3)
    ap.add_argument("--min-size", type=int, default=30)
    ap.add_argument("--seconds", type=float, default=3.0)
    args = ap.parse_args()
    os.makedirs(args.dir, exist_ok=True)
    paths = frames(args.dir)
    result = {"frames": paths, "opencv": None}
    try:
        import cv2
        if hasattr(cv2, "CascadeClassifier"):
            clf = cv2.CascadeClassifier(CASCADE)
            # Gray frames, as engage's side of the bench times detection on gray images.
            imgs = [cv2.cvtColor(cv2.imread(p, cv2.IMREAD_COLOR), cv2.COLOR_BGR2GRAY)
                    for p in paths]
            threads = cv2.getNumberOfCPUs()
            fps, _ = bench(clf, imgs, args, threads)
            fps1, cpu_fps1 = bench(clf, imgs, args, 1)
            result["opencv"] = {
                "version": cv2.__version__,
                "threads": threads,
                "fps": fps,
                "fps_1_thread": fps1,
                "cpu_fps_1_thread": cpu_fps1,
            }
    except ImportError:
        pass
    print(json.dumps(result))


if __name__ == "__main__":
    main()
