#!/usr/bin/env python3
"""Compare `engage faces --json` with OpenCV's CascadeClassifier.detectMultiScale, box for box.

Test images are generated at run time from the public-domain pictures shipped with
scikit-image (the NASA astronaut portrait, the cameraman, coffee, the cat, the rocket, ...)
when it is installed, and always from the astronaut crop shipped in the repository
(src/sensors/face/testdata), plus scaled, cropped, mirrored and tiled variants, written as PNG
so both sides read the same pixels. OpenCV reads each PNG as BGR and converts to gray itself,
as engage does.

The first comparison is `engage faces IMG` with no flags against `detectMultiScale(img)` with
no arguments: engage's defaults are OpenCV's. Then a few other parameter sets.

Usage: python3 tests/faces_opencv.py [--engage PATH] [--out DIR] [--quick]
Needs an OpenCV with CascadeClassifier (opencv-python-headless 4.x; OpenCV 5 moved it out of
the main module); exits 0 with "SKIP" when it is missing. `.ci/run` runs it.
Exit code 1 when any box differs.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CASCADE = os.path.join(ROOT, "src", "sensors", "face", "haarcascade_frontalface_default.xml")
TESTDATA = os.path.join(ROOT, "src", "sensors", "face", "testdata", "astronaut_face_96.png")
# (scale_factor, min_neighbors, min_size): None = no flags against OpenCV's defaults, then
# the extraction default, raw windows, and a few others.
PARAMS = [None, (1.1, 3, 30), (1.1, 0, 30), (1.2, 5, 40), (1.05, 3, 24), (1.3, 2, 60), (2.5, 1, 24)]
SKIMAGE = ["astronaut", "camera", "coffee", "chelsea", "rocket", "coins", "moon", "page", "text",
           "horse", "hubble_deep_field", "immunohistochemistry", "motorcycle_left", "retina",
           "brick", "grass", "gravel", "logo", "cell", "clock"]


def skip(msg):
    print("SKIP:", msg)
    sys.exit(0)


def make_images(out, quick):
    import numpy as np
    import cv2

    def bgr(a):
        if a.dtype != np.uint8:
            a = (255 * (a - a.min()) / max(float(a.max() - a.min()), 1e-9)).astype(np.uint8)
        if a.ndim == 2:
            return cv2.cvtColor(a, cv2.COLOR_GRAY2BGR)
        if a.shape[2] == 4:
            a = a[..., :3]
        return np.ascontiguousarray(a[..., ::-1])

    images = {}
    try:
        import skimage.data as data
    except ImportError:
        data = None
        print("  (no scikit-image: the shipped astronaut crop and its variants only)")
    for name in (SKIMAGE[:5] if quick else SKIMAGE) if data else []:
        try:
            images[name] = bgr(getattr(data, name)())
        except Exception as e:  # some pictures need a download; use those that are shipped
            print(f"  (no {name}: {type(e).__name__})")
    rng = np.random.default_rng(7)
    crop = cv2.imread(TESTDATA, cv2.IMREAD_COLOR)
    images["crop96"] = crop
    # the crop at several sizes on textured and flat backgrounds, 640x480 like the Kinect
    scene = (rng.integers(60, 200, (480, 640, 3), dtype=np.uint8) // 2 + 60).astype(np.uint8)
    scene = cv2.GaussianBlur(scene, (5, 5), 1.5)
    for side, x, y in [(96, 40, 40), (150, 300, 80), (48, 520, 300), (220, 60, 220), (34, 400, 420)]:
        scene[y:y + side, x:x + side] = cv2.resize(crop, (side, side), interpolation=cv2.INTER_AREA)
    images["scene_640x480"] = scene
    flat = np.full((240, 320, 3), 128, np.uint8)
    flat[60:156, 100:196] = crop
    images["flat_320x240"] = flat
    images["crop_mirror"] = crop[:, ::-1].copy()
    images["crop_x2"] = cv2.resize(crop, None, fx=2.0, fy=2.0, interpolation=cv2.INTER_LINEAR)
    images["crop_x1.37"] = cv2.resize(crop, None, fx=1.37, fy=1.37, interpolation=cv2.INTER_LINEAR)
    images["crop_dark"] = (crop.astype(np.float32) * 0.45).astype(np.uint8)
    if "astronaut" in images:
        a = images["astronaut"]
        images["astronaut_640x480"] = cv2.resize(a, (640, 480), interpolation=cv2.INTER_AREA)
        for f in (0.45, 0.7, 1.3):
            images[f"astronaut_x{f}"] = cv2.resize(a, None, fx=f, fy=f, interpolation=cv2.INTER_LINEAR)
        images["astronaut_crop"] = a[40:330, 90:350].copy()
        images["astronaut_mirror"] = a[:, ::-1].copy()
        images["astronaut_dark"] = (a.astype(np.float32) * 0.45).astype(np.uint8)
        if "camera" in images:
            c = images["camera"]
            images["camera_crop"] = c[20:260, 150:470].copy()
            images["tiled"] = np.hstack([cv2.resize(a, (256, 256)), cv2.resize(c, (256, 256)),
                                         a[100:356, 128:384]])
    images["noise"] = rng.integers(0, 256, (240, 320, 3), dtype=np.uint8)
    paths = []
    for name, img in images.items():
        p = os.path.join(out, name + ".png")
        cv2.imwrite(p, img)
        paths.append(p)
    return paths


def find_engage(given):
    if given:
        return given
    for p in ("target/release/engage", "target/debug/engage"):
        full = os.path.join(ROOT, p)
        if os.path.exists(full):
            return full
    return shutil.which("engage")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--engage")
    ap.add_argument("--out")
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    try:
        import cv2
    except ImportError:
        skip("python3 cannot import cv2")
    if not hasattr(cv2, "CascadeClassifier"):
        skip(f"cv2 {cv2.__version__} has no CascadeClassifier (install opencv-python-headless<5)")
    engage = find_engage(args.engage)
    if not engage:
        skip("no engage binary (cargo build first or pass --engage)")
    out = args.out or tempfile.mkdtemp(prefix="engage_faces_")
    os.makedirs(out, exist_ok=True)
    paths = make_images(out, args.quick)
    clf = cv2.CascadeClassifier(CASCADE)
    assert not clf.empty()
    total = equal = 0
    boxes_cv = boxes_en = 0
    report = []
    for params in PARAMS[:2] if args.quick else PARAMS:
        flags = [] if params is None else ["--scale-factor", str(params[0]), "--min-neighbors",
                                           str(params[1]), "--min-size", str(params[2])]
        label = "defaults" if params is None else "sf={} mn={} ms={}".format(*params)
        res = subprocess.run([engage, "-q", "faces", "--json", *flags, *paths], capture_output=True, text=True)
        if res.returncode != 0:
            print(res.stderr)
            sys.exit(1)
        ours = {r["image"]: r["faces"] for r in json.loads(res.stdout)}
        for p in paths:
            img = cv2.imread(p, cv2.IMREAD_COLOR)
            if params is None:
                cv = clf.detectMultiScale(img)
            else:
                sf, mn, ms = params
                cv = clf.detectMultiScale(img, scaleFactor=sf, minNeighbors=mn, minSize=(ms, ms))
            cvset = sorted(tuple(int(v) for v in r) for r in cv)
            enset = sorted((f["x"], f["y"], f["width"], f["height"]) for f in ours[p])
            total += 1
            boxes_cv += len(cvset)
            boxes_en += len(enset)
            same = cvset == enset
            equal += same
            if not same:
                only_cv = sorted(set(cvset) - set(enset))
                only_en = sorted(set(enset) - set(cvset))
                report.append(f"  DIFF {os.path.basename(p)} {label}: opencv {len(cvset)} engage "
                              f"{len(enset)}; only opencv {only_cv[:5]}; only engage {only_en[:5]}")
            elif (params is None or params[1] > 0) and cvset:
                report.append(f"  same {os.path.basename(p)} {label}: {cvset}")
    print(f"OpenCV {cv2.__version__} vs {engage}: {len(paths)} images x {len(PARAMS[:2] if args.quick else PARAMS)} "
          f"parameter sets")
    print("\n".join(report))
    print(f"identical box lists: {equal}/{total} ({100.0 * equal / total:.1f}%); boxes opencv {boxes_cv}, "
          f"engage {boxes_en}")
    sys.exit(0 if equal == total else 1)


if __name__ == "__main__":
    main()
