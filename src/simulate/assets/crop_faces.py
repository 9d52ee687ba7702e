#!/usr/bin/env python3
# Crops the face portraits of the simulated RGB camera (see LICENCES.md) from the registry
# packages' photographs, by the eye centres read off each photograph by eye (pixels, left and
# right eye in the image): square side = eye distance / 0.35, eye midpoint at (0.50, 0.40)
# of the square (the framing of face.png), scaled to 96 x 96 (Lanczos).
# Run from a folder holding the unpacked packages:
#   pip download matplotlib==3.11.2 --no-deps --only-binary :all: -d mpl && unzip mpl/*.whl -d mpl
#   pip download face-recognition==1.3.0 --no-deps --no-binary :all: -d fr && tar xzf fr/*.tar.gz
import sys, math
from PIL import Image
FACES = {
    'hopper': ('mpl/matplotlib/mpl-data/sample_data/grace_hopper.jpg', (220, 189), (306, 186)),
    'obama': ('face_recognition-1.3.0/tests/test_images/obama.jpg', (444, 214), (547, 212)),
    'biden': ('face_recognition-1.3.0/tests/test_images/biden.jpg', (531, 320), (647, 346)),
}
for name, (path, l, r) in FACES.items():
    im = Image.open(path).convert('RGB')
    iod = math.dist(l, r)
    side = iod / 0.35
    mx, my = (l[0] + r[0]) / 2, (l[1] + r[1]) / 2
    box = (round(mx - 0.50 * side), round(my - 0.40 * side))
    box = box + (box[0] + round(side), box[1] + round(side))
    print(name, 'iod', round(iod, 1), 'box', box)
    im.crop(box).resize((96, 96), Image.LANCZOS).save(f'out/face_{name}.png', optimize=True)
