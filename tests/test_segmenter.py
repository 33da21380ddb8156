"""The geometric segmenter on simulated frames: well-formed masks, 'not found' for unknown phrases, size limits."""
import numpy as np
import pytest

from ovalgrasp.errors import InvalidInput
from ovalgrasp.codecs import decode_rgb, encode_png
from ovalgrasp.types import Frame
from segmenter.geometric import GeometricSegmenter
from sim.suite import load_scene


@pytest.fixture(scope="module")
def kettle(suite_dir):
    s = load_scene(suite_dir / "scenes" / "single-01-kettle")
    return s, Frame(s.rgb, s.depth, s.intrinsics, s.T_world_cam)


def test_masks_for_three_or_more_phrases_are_well_formed(kettle):
    scene, frame = kettle
    seg = GeometricSegmenter().segment(frame, "kettle", ["handle"], ["spout", "lid"])
    assert [p.name for p in seg.parts] == ["handle", "spout", "lid"]
    assert seg.object.found and seg.object.mask.shape == scene.depth.shape
    obj_iou = (seg.object.mask & scene.object_mask(0)).sum() / (seg.object.mask | scene.object_mask(0)).sum()
    assert obj_iou > 0.8
    for p in seg.parts:
        assert p.found and p.mask.dtype == bool and p.mask.shape == scene.depth.shape and 0 < p.confidence <= 1
        assert not (p.mask & ~seg.object.mask).any()  # parts lie inside the object
    # the handle and the spout land on the right sides
    for p in seg.parts:
        gt = scene.part_mask(0, p.name)
        assert (p.mask & gt).sum() > 0.5 * (p.mask & scene.object_mask(0)).sum(), p.name


def test_unknown_phrases_are_not_found_not_errors(kettle):
    _, frame = kettle
    seg = GeometricSegmenter().segment(frame, "kettle", ["flux capacitor"], ["handle"])
    assert seg.parts[0].found is False and seg.parts[0].mask is None and seg.parts[0].confidence == 0.0
    assert seg.parts[1].found
    unknown_object = GeometricSegmenter().segment(frame, "spaceship", ["wing"], [])
    assert unknown_object.object.found and not unknown_object.parts[0].found  # nothing to split it by


@pytest.mark.parametrize("size", [(1, 1), (8000, 8000)])
def test_tiny_and_huge_images_are_refused(size):
    h, w = size
    with pytest.raises(InvalidInput, match="image size"):
        decode_rgb(encode_png(np.zeros((h, w, 3), np.uint8)))


def test_a_colour_word_picks_the_object_in_clutter_and_an_absent_colour_is_not_found(suite_dir):
    """Every object of the cluttered scenes, asked for by its type, with and without its colour word."""
    from ovalgrasp.colours import COLOURS, colour_share
    from sim.suite import load_trials
    _, trials = load_trials(suite_dir)
    g = GeometricSegmenter()
    plain = coloured = asked = absent_checked = 0
    for t in (t for t in trials if t.kind == "clutter"):
        scene = load_scene(suite_dir / "scenes" / t.scene)
        frame = Frame(scene.rgb, scene.depth, scene.intrinsics, scene.T_world_cam)
        for j, placement in enumerate(scene.meta["placements"]):
            obj, mask = placement["type"].replace("_", " "), scene.object_mask(j)
            if mask.sum() < 200 or obj not in g.kb.objects:
                continue
            colour = max(COLOURS, key=lambda c: colour_share(scene.rgb, mask, c))

            def on_it(attributes):
                seg = g.segment(frame, obj, [], [], attributes)
                return seg.object.found and (seg.object.mask & mask).sum() > 0.5 * seg.object.mask.sum()
            asked += 1
            plain += on_it(())
            coloured += on_it((colour,))
        missing = [c for c in COLOURS if colour_share(scene.rgb, scene.labels > 0, c) < 0.005]
        if missing and absent_checked < 3:
            seg = g.segment(frame, t.object, list(t.desirable), [], (missing[0],))
            assert not seg.object.found and not any(p.found for p in seg.parts)
            absent_checked += 1
    assert coloured >= plain + 5 and coloured >= 0.85 * asked and absent_checked == 3


def test_colour_words_before_the_object_become_attributes():
    from llm_decomposer.core import KnowledgeBaseDecomposer
    d = KnowledgeBaseDecomposer(embeddings=False)
    assert d.decompose("hand me the red mug").attributes == ("red",)
    assert d.decompose("put the mug on the red shelf").attributes == ()
    assert d.decompose("pour the tea from the dark blue kettle").attributes == ("blue",)


def test_a_qr_code_on_the_box_is_found_by_opencvs_detector(suite_dir):
    """A QR code large enough for OpenCV's detector, printed on the cereal box's front, is the box's code."""
    import cv2
    scene = load_scene(suite_dir / "scenes" / "single-19-cereal_box")
    rgb = scene.rgb.copy()
    qr = cv2.QRCodeEncoder.create().encode("ovalgrasp part test")
    qr = cv2.resize(qr, None, fx=3, fy=3, interpolation=cv2.INTER_NEAREST)
    box = scene.object_mask(0)
    ys, xs = np.nonzero(cv2.erode(box.astype(np.uint8), np.ones((qr.shape[0] + 9,) * 2, np.uint8)))
    assert len(ys), "the box's face must hold the code"
    y0, x0 = int(np.median(ys)) - qr.shape[0] // 2, int(np.median(xs)) - qr.shape[1] // 2
    rgb[y0:y0 + qr.shape[0], x0:x0 + qr.shape[1]] = qr[..., None]
    printed = np.zeros(box.shape, bool)  # the code itself, without its white quiet zone
    dark_y, dark_x = np.nonzero(qr < 128)
    printed[y0 + dark_y.min():y0 + dark_y.max() + 1, x0 + dark_x.min():x0 + dark_x.max() + 1] = True
    from segmenter.geometric import _opencv_codes
    assert len(_opencv_codes(rgb)) == 1  # the detector's path, not the bar-density fallback
    seg = GeometricSegmenter().segment(Frame(rgb, scene.depth, scene.intrinsics, scene.T_world_cam), "cereal box",
                                       ["box"], ["qr code"])
    code = seg.parts[1]
    assert code.found
    assert (code.mask & printed).sum() / (code.mask | printed).sum() > 0.85
    assert not (seg.parts[0].mask & code.mask).any()  # the box part gives the code's pixels up


def _box_points(lo, hi, step=0.004):
    axes = [np.arange(a, b + 1e-9, step) for a, b in zip(lo, hi)]
    return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)


@pytest.mark.parametrize("gap,joined", [(0.04, True), (0.09, False)])
def test_fragments_of_an_occluded_object_compete_as_one(gap, joined):
    """A ladle cut in two by an occluder: bowl and handle fragments, each too small alone, beat a whole
    flashlight-sized distractor when they are close enough to be one object; far apart they are not joined."""
    from ovalgrasp.knowledge import load_knowledge_base
    from segmenter.geometric import REJOIN_GAP_M, choose_target
    assert 0.04 < REJOIN_GAP_M < 0.09
    bowl = _box_points((0.0, 0.0, 0.005), (0.08, 0.07, 0.045))
    handle = _box_points((0.08 + gap, 0.03, 0.005), (0.08 + gap + 0.14, 0.05, 0.012))
    distractor = _box_points((0.5, 0.0, 0.005), (0.66, 0.12, 0.05))
    world = np.concatenate([bowl, handle, distractor])
    labels = np.repeat([0, 1, 2], [len(bowl), len(handle), len(distractor)])
    pixels = np.stack(np.unravel_index(np.arange(len(world)), (480, 640))[::-1], axis=1)
    choice = choose_target(load_knowledge_base().objects["ladle"], labels, world, np.zeros((480, 640, 3), np.uint8),
                           pixels)
    assert sorted(choice.members) == ([0, 1] if joined else [2])
    assert choice.margin > 0


@pytest.mark.parametrize("gap,joined", [(0.002, True), (0.01, True), (0.02, False)])
def test_clusters_that_touch_are_one_object_unless_that_fits_it_worse(gap, joined):
    """Clustering splits a thin-walled cup where only its rim joins the handle: touching clusters join even when
    the handle makes the footprint a little less typical. A rim seen edge-on loses its flying pixels, so a
    saucepan's wall and its inside come out up to a centimetre apart; the same handle 2 cm away is another
    object."""
    from ovalgrasp.knowledge import load_knowledge_base
    from segmenter.geometric import REJOIN_GAIN, _size_cost, choose_target
    info = load_knowledge_base().objects["measuring cup"]
    body = _box_points((0.0, 0.0, 0.004), (0.1, 0.1, 0.1))
    handle = _box_points((0.1 + gap, 0.044, 0.092), (0.14, 0.056, 0.1))
    world = np.concatenate([body, handle])
    both = _size_cost(info, world.min(axis=0), world.max(axis=0), len(world))
    alone = _size_cost(info, body.min(axis=0), body.max(axis=0), len(body))
    assert alone < both < alone + REJOIN_GAIN  # the join fits the priors a little worse
    labels = np.repeat([0, 1], [len(body), len(handle)])
    pixels = np.stack(np.unravel_index(np.arange(len(world)), (480, 640))[::-1], axis=1)
    choice = choose_target(info, labels, world, np.zeros((480, 640, 3), np.uint8), pixels)
    assert sorted(choice.members) == ([0, 1] if joined else [0])


@pytest.mark.parametrize("colour,joined", [((60, 140, 60), True), ((200, 40, 40), False)])
def test_pieces_either_side_of_an_occluder_join_when_they_are_one_colour(colour, joined):
    """A teapot cut by the bottle in front of it: its handle comes out as a cluster 3 cm from the body, not touching
    it. Joining it fits the priors a little worse (less than REJOIN_GAIN), so as a mere neighbour it stayed out;
    seen on the far side of a nearer object and of the body's colour it joins as a touching piece does. A red piece
    there is something else."""
    from ovalgrasp.knowledge import load_knowledge_base
    from segmenter.geometric import REJOIN_GAIN, _size_cost, choose_target
    info = load_knowledge_base().objects["teapot"]
    body = _box_points((0.0, 0.0, 0.004), (0.16, 0.14, 0.14))
    handle = _box_points((0.19, 0.06, 0.03), (0.22, 0.08, 0.11))
    bottle = _box_points((0.16, -0.1, 0.004), (0.19, -0.06, 0.2))  # nearer the camera, in front of the gap
    both = np.concatenate([body, handle])
    alone = _size_cost(info, body.min(axis=0), body.max(axis=0), len(body))
    assert alone < _size_cost(info, both.min(axis=0), both.max(axis=0), len(both)) < alone + REJOIN_GAIN
    world = np.concatenate([body, handle, bottle])
    labels = np.repeat([0, 1, 2], [len(body), len(handle), len(bottle)])

    def block(n, u0, u1):  # n pixels filling columns u0..u1 from row 100 down
        k = np.arange(n)
        return np.c_[u0 + k % (u1 - u0), 100 + k // (u1 - u0)]
    pixels = np.concatenate([block(len(body), 100, 300), block(len(handle), 360, 380), block(len(bottle), 300, 360)])
    assert pixels[:, 1].max() < 480
    range_m = np.where(labels == 2, 0.8, 1.0)
    rgb = np.zeros((480, 640, 3), np.uint8)
    rgb[pixels[labels == 0, 1], pixels[labels == 0, 0]] = (60, 140, 60)
    rgb[pixels[labels == 1, 1], pixels[labels == 1, 0]] = colour
    rgb[pixels[labels == 2, 1], pixels[labels == 2, 0]] = (230, 230, 230)
    choice = choose_target(info, labels, world, rgb, pixels, range_m=range_m)
    assert sorted(choice.members) == ([0, 1] if joined else [0])
    hinted = np.zeros((480, 640), np.float32)
    hinted[150, 150] = 1.0  # a click on the body: the same answer
    assert sorted(choose_target(info, labels, world, rgb, pixels, hint=hinted, range_m=range_m).members) == sorted(
        choice.members)


def test_a_looped_handle_is_one_of_the_larger_protrusions():
    """A teapot's handle returns to the body at its top, its spout does not. A few points beside the lid's knob
    that stick out past a body surface narrowed by an occluder return even more: they are no handle."""
    from segmenter.geometric import LOOP_MIN_SHARE, GeometricSegmenter
    s = np.linspace(0, 1, 120)
    handle = np.c_[-0.06 - 0.03 * np.sin(np.pi * s), np.zeros_like(s), 0.03 + 0.08 * s]  # out and back in
    spout = np.c_[0.06 + 0.06 * s, np.zeros_like(s), 0.04 + 0.07 * s]  # out to a free tip at the top
    k = np.linspace(0, 1, 12)
    knob = np.c_[0.01 + 0.02 * (1 - k), np.full_like(k, 0.05), 0.13 + 0.01 * k]  # narrowing to the top
    assert len(knob) < LOOP_MIN_SHARE * len(handle)
    world = np.concatenate([handle, spout, knob])
    zf = world[:, 2] / world[:, 2].max()
    reach = np.abs(world[:, 0])
    sel, _ = GeometricSegmenter._protrusion("looped", world, zf, reach, np.ones(len(world), bool))
    assert np.array_equal(sel, np.r_[np.ones(len(handle), bool), np.zeros(len(spout) + len(knob), bool)])


def test_a_hint_on_a_fragment_takes_the_best_candidate_that_holds_it():
    """Growth is greedy: a ladle's body alone stops short of a stray piece of its handle's end that fits it a
    little better (less than REJOIN_GAIN), which the piece's own candidate takes in. A hint on the body means
    the ladle the unhinted choice finds, not the body alone."""
    from ovalgrasp.knowledge import load_knowledge_base
    from segmenter.geometric import REJOIN_GAIN, _size_cost, choose_target
    info = load_knowledge_base().objects["ladle"]
    body = np.concatenate([_box_points((0.0, 0.0, 0.005), (0.08, 0.07, 0.045)),
                           _box_points((0.08, 0.03, 0.005), (0.24, 0.05, 0.012))])
    end = _box_points((0.26, 0.03, 0.005), (0.28, 0.05, 0.012))
    world = np.concatenate([body, end])
    gain = _size_cost(info, body.min(axis=0), body.max(axis=0), len(body)) - _size_cost(
        info, world.min(axis=0), world.max(axis=0), len(world))
    assert 0 < gain < REJOIN_GAIN
    labels = np.repeat([0, 1], [len(body), len(end)])
    pixels = np.stack(np.unravel_index(np.arange(len(world)), (480, 640))[::-1], axis=1)
    rgb = np.zeros((480, 640, 3), np.uint8)
    assert sorted(choose_target(info, labels, world, rgb, pixels).members) == [0, 1]
    click = np.zeros((480, 640), np.float32)
    click[pixels[10, 1], pixels[10, 0]] = 1.0  # on the body
    assert sorted(choose_target(info, labels, world, rgb, pixels, hint=click).members) == [0, 1]


def test_a_click_inside_an_outline_is_that_object():
    """A pan seen from above: its floor lies too low to cluster, so a click there covers no point; the hint is
    the cluster whose outline in the image encloses the click (the innermost). A click on a part lying flat beyond
    a cluster's end (a fork's tines), inside no outline, is the cluster nearest it on the table; a click on the table
    far from every cluster finds nothing."""
    import cv2

    from segmenter.geometric import HINT_REACH_M, _hinted_cluster
    angles = np.linspace(0, 2 * np.pi, 400, endpoint=False)
    ring = np.c_[200 + 80 * np.cos(angles), 200 + 80 * np.sin(angles)]
    inner = np.c_[200 + 30 * np.cos(angles), 230 + 30 * np.sin(angles)]  # a spoon left in the pan, also a ring
    beside = np.c_[np.repeat(np.arange(400, 420), 20), np.tile(np.arange(190, 210), 20)]
    flat = np.c_[np.repeat(np.arange(440, 470), 20), np.tile(np.arange(190, 210), 30)]  # the tines, on the table
    table = np.c_[np.repeat(np.arange(560, 620), 20), np.tile(np.arange(390, 410), 60)]
    pixels = np.concatenate([ring, inner, beside, flat, table]).round().astype(int)
    labels = np.repeat([0, 1, 2, -1, -1], [len(ring), len(inner), len(beside), len(flat), len(table)])
    world = np.c_[pixels * 0.001, np.where(labels >= 0, 0.02, 0.0)]  # 1 mm per pixel on the table
    members_of = {i: labels == i for i in range(3)}

    def click(u, v):
        region = np.zeros((480, 640), np.float32)
        region[v, u] = 1.0
        return _hinted_cluster(cv2.GaussianBlur(region, (0, 0), 6.0), [0, 1, 2], members_of, pixels, world)
    assert click(200, 160) == 0  # inside the pan, beside the spoon
    assert click(200, 230) == 1  # inside both outlines: the innermost
    assert click(410, 200) == 2  # on a cluster's points
    assert click(460, 200) == 2 and 0.021 < HINT_REACH_M  # on the tines, 21-50 mm beyond the handle's end
    assert click(590, 400) is None  # on the table, 15 cm from everything
    assert click(600, 50) is None  # on no lifted point


def test_a_string_bed_is_what_lies_well_inside_its_frame():
    """A racket's head seen from above: an oval frame 2 cm wide round a bed of strings. The points farther inside
    the outline than a quarter of the deepest one's depth are the strings; the frame's are not, nor anything
    outside the part, and a stray piece of the part beside it changes nothing; a part on a line has no inside."""
    from segmenter.geometric import _inside_outline
    a, b = 0.14, 0.10
    x, y = np.meshgrid(np.arange(-a, a, 0.004), np.arange(-b, b, 0.004))
    x, y = x.ravel(), y.ravel()
    r = (x / a) ** 2 + (y / b) ** 2
    head = r <= 1
    frame = head & (((x / (a - 0.02)) ** 2 + (y / (b - 0.02)) ** 2) > 1)
    world = np.c_[x, y, np.full(len(x), 0.015)]
    strings = _inside_outline(world, head, 0.25)
    assert not (strings & ~head).any()
    assert not (strings & frame).any()
    bed = head & ~frame
    assert strings[bed].mean() > 0.6  # all but the strings within ~2.5 cm of the outline
    u, v = np.meshgrid(np.arange(-0.03, 0.03, 0.004), np.arange(-0.03, 0.03, 0.004))
    stray = np.c_[u.ravel() + 0.22, v.ravel() - 0.12, np.full(u.size, 0.003)]  # a piece of the part beside it
    with_stray = _inside_outline(np.r_[world, stray], np.r_[head, np.ones(len(stray), bool)], 0.25)
    assert (with_stray[:len(world)] == strings).all() and not with_stray[len(world):].any()
    on_a_line = np.c_[x, np.zeros(len(x)), np.zeros(len(x))]
    assert not _inside_outline(on_a_line, head, 0.25).any()


def test_an_unknown_object_named_by_its_colour_is_the_cluster_of_that_colour():
    """No priors for a "spaceship", but "the red spaceship" is the red cluster, not the biggest one; a
    colour no cluster has → not found."""
    from segmenter.geometric import choose_target
    big = _box_points((0.0, 0.0, 0.01), (0.12, 0.12, 0.1))
    small = _box_points((0.3, 0.0, 0.01), (0.36, 0.06, 0.05))
    world = np.concatenate([big, small])
    labels = np.repeat([0, 1], [len(big), len(small)])
    pixels = np.stack(np.unravel_index(np.arange(len(world)), (480, 640))[::-1], axis=1)
    rgb = np.full((480, 640, 3), (40, 90, 200), np.uint8)  # blue
    red = np.zeros((480, 640), bool)
    red[pixels[labels == 1, 1], pixels[labels == 1, 0]] = True
    rgb[red] = (200, 30, 30)
    assert choose_target(None, labels, world, rgb, pixels).members == [0]
    assert choose_target(None, labels, world, rgb, pixels, ("red",)).members == [1]
    assert choose_target(None, labels, world, rgb, pixels, ("yellow",)) is None


def test_a_part_lying_flat_joins_the_object_and_its_shadow_does_not():
    """A tong's lower arm lies inside the plane's depth noise: its colour, not its height, tells it from the
    table; a shadow (the table's colour, darker) and a wall's foot beyond the table stay out."""
    from segmenter.geometric import flat_extension
    H, W = 120, 160
    rgb = np.full((H, W, 3), (180, 150, 120), np.uint8)  # a wooden table
    table = np.zeros((H, W), bool)
    table[20:, :] = True
    mask = np.zeros((H, W), bool)
    mask[60:70, 40:80] = True  # the clustered upper arm
    rgb[70:76, 40:100] = (90, 60, 160)  # the flat lower arm, touching it
    rgb[52:60, 40:80] = (90, 75, 60)  # the arm's shadow: the table at half brightness
    rgb[20:30, :] = (200, 60, 60)  # something red far away, not touching the object
    flat = flat_extension(mask, rgb, table, np.zeros_like(mask))
    assert flat[70:76, 40:100].all()
    assert not flat[52:60].any() and not flat[20:30].any() and not flat[mask].any()
    rgb[76:120, 95:100] = (90, 60, 160)  # the arm's colour runs on into a cloth that covers the table's edge:
    rgb[100:120, :] = (90, 60, 160)  # a region many times the object is the table's pattern, not a part
    assert not flat_extension(mask, rgb, table, np.zeros_like(mask)).any()


def test_a_flat_part_within_the_planes_noise_joins_the_object_by_its_height():
    # A pizza wheel lying flat, 3 mm thick, steel on a grey table: no colour of its own and each point's height
    # within the plane's noise (σ 1.5 mm), but its area's median stands clear of the table's.
    from ovalgrasp.geometry import Tabletop
    from segmenter.geometric import TABLE_HEIGHT, raised_flat
    rng = np.random.default_rng(5)
    H, W = 80, 120
    v, u = np.mgrid[0:H, 0:W]
    height = rng.normal(0.0, 0.0015, (H, W))
    handle = (v >= 30) & (v < 50) & (u >= 20) & (u < 60)
    wheel = (v >= 28) & (v < 52) & (u >= 60) & (u < 88)
    apart = (v >= 5) & (v < 20) & (u >= 95) & (u < 115)  # another flat thing, not touching the object
    height[handle] = 0.03
    height[wheel | apart] += 0.003
    pixels = np.c_[u.ravel(), v.ravel()]
    top = Tabletop(np.eye(4), 0.0, pixels, np.zeros((H * W, 3)), np.zeros((H * W, 3)), height.ravel(), False)
    table = height < TABLE_HEIGHT
    got = raised_flat(handle, top, table, np.zeros((H, W), bool))
    assert (got & wheel).sum() >= 0.9 * wheel.sum()
    assert not got[apart].any() and not got[handle].any() and (got & ~wheel).sum() <= 0.05 * wheel.sum()
    assert not raised_flat(handle, top, table, wheel).any()  # another object's pixels stay its own
    flat_table = rng.normal(0.0, 0.0015, (H, W))
    flat_table[handle] = 0.03
    top_plain = Tabletop(np.eye(4), 0.0, pixels, top.points_cam, top.points_world, flat_table.ravel(), False)
    assert raised_flat(handle, top_plain, flat_table < TABLE_HEIGHT, np.zeros((H, W), bool)).sum() <= 20


def test_the_thick_part_of_a_silhouette_drops_a_handle_and_keeps_the_body():
    from segmenter.geometric import _thick
    mask = np.zeros((200, 200), bool)
    mask[40:160, 60:120] = True  # a body 60 px wide
    mask[70:130, 120:150] = False
    mask[70:75, 120:150] = mask[125:130, 120:150] = mask[70:130, 145:150] = True  # a loop handle 5 px thick
    thick = _thick(mask)
    assert thick[45:155, 65:115].all() and not thick[:, 121:].any()
    assert _thick(np.ones((60, 80), bool)).all()  # a mask filling the frame has no empty pixel to measure from


@pytest.mark.parametrize("upside_down", [False, True])
def test_a_cap_is_found_on_the_narrow_end_even_when_the_bottle_stands_on_it(upside_down):
    from ovalgrasp.knowledge import load_knowledge_base
    seg = GeometricSegmenter()
    info = load_knowledge_base().objects["ketchup bottle"]
    # a squeeze bottle: 6 cm wide body, a 3 cm cap at the top (or, upside down, at the bottom)
    z = np.linspace(0.0, 0.2, 400)
    zf = z / 0.2
    cap_end = zf <= 0.15 if upside_down else zf >= 0.85
    across = np.where(cap_end, 0.015, 0.03)
    lateral = np.concatenate([-across, across])
    zf2 = np.concatenate([zf, zf])
    assert seg._bottom_narrower(lateral, zf2, 0.15) == upside_down
    assert info.parts["cap"].rule == {"narrow_end": 0.15}


def test_an_occluder_beside_a_region_is_seen_in_the_depth():
    from segmenter.geometric import _occluded
    depth = np.full((100, 100), 1.0, np.float32)
    obj = np.zeros((100, 100), bool)
    obj[20:80, 40:60] = True
    depth[obj] = 0.8
    bottom = obj & (np.arange(100)[:, None] >= 65)
    assert not _occluded(depth, bottom, obj)  # the table behind, farther than the object
    depth[60:100, 25:40] = 0.6  # a mug in front, beside the bottom
    assert _occluded(depth, bottom, obj)


def test_the_thick_section_of_a_rolling_pin_is_its_roller():
    from segmenter.geometric import _thick_section
    tf = np.linspace(0, 1, 600)
    height = np.where((tf > 0.25) & (tf < 0.75), 0.06, 0.03)  # the roller between two thinner handles
    thick = _thick_section(tf, height)
    assert thick[(tf > 0.27) & (tf < 0.73)].all() and not thick[(tf < 0.2) | (tf > 0.8)].any()


def test_a_small_end_is_cut_where_its_step_lies_when_the_bins_are_fine_enough():
    from segmenter.geometric import _step_along
    tf = np.linspace(0, 1, 3000)
    width = np.where(tf < 0.05, 0.004, 0.03)  # a ferrule 5% of the length
    assert _step_along(tf, width, 0.06) >= 0.15  # 20 bins search cuts from 15% only
    assert abs(_step_along(tf, width, 0.06, bins=50) - 0.05) <= 0.021


def test_a_thick_section_follows_its_colour_where_it_tapers():
    from segmenter.geometric import _thick_section
    tf = np.linspace(0, 1, 1000)
    # an umbrella lying down: steel shaft, a fabric canopy thick in its middle and tapering to its steel tip
    height = np.where(tf < 0.2, 0.01, np.interp(tf, [0.2, 0.5, 1.0], [0.03, 0.06, 0.012]))
    fabric, steel = np.array([50.0, 40.0, 20.0]), np.array([70.0, 0.0, 0.0])
    colour = np.where(((tf >= 0.2) & (tf < 0.98))[:, None], fabric, steel)
    canopy = (tf >= 0.2) & (tf < 0.98)
    by_height = _thick_section(tf, height)
    assert not by_height[(tf > 0.85) & canopy].any()  # the taper is thinner than the profile's middle
    by_colour = _thick_section(tf, height, colour)
    assert by_colour[canopy & (tf > 0.25)].all() and not by_colour[~canopy].any()
    # its strap, a band of another colour on 15% of the thick run, leaves the fabric the colour to follow
    strapped = colour.copy()
    strapped[(tf >= 0.45) & (tf < 0.53)] = (30.0, 10.0, 5.0)
    assert (_thick_section(tf, height, strapped) == by_colour).all()
    # one material throughout (a rolling pin's handles of the roller's wood): thickness alone decides
    assert (_thick_section(tf, height, np.tile(fabric, (len(tf), 1))) == by_height).all()


def test_a_fitting_takes_back_its_sides_by_colour_only_against_what_it_sits_on():
    from segmenter.geometric import _grow_by_colour, _grown
    lab = np.zeros((60, 60, 3), np.float32)
    lab[:] = (60.0, -40.0, 10.0)  # a green lid
    knob = np.zeros((60, 60), bool)
    knob[20:32, 25:35] = True  # within COLOUR_GROW_STEPS of the found rows
    lab[knob] = (30.0, 20.0, 30.0)  # a brown knob
    found = np.zeros_like(knob)
    found[20:26, 25:35] = True  # the top rule took its top rows only
    rest = ~found
    _grow_by_colour(lab, found, rest, reference=_grown(found, 2) & rest)
    assert (found == knob).all() and not (rest & knob).any()
    # a red cap on a carton's red print: the print round it is the cap's colour, so nothing moves
    lab[:] = (90.0, 0.0, 0.0)  # the carton's white body, most of what is not the cap
    lab[:20, :] = (45.0, 60.0, 30.0)  # its red print round the cap
    cap = np.zeros_like(knob)
    cap[5:11, 25:35] = True
    before = cap.copy()
    _grow_by_colour(lab, cap, ~cap, reference=_grown(cap, 2) & ~cap)
    assert (cap == before).all()
    _grow_by_colour(lab, cap, ~cap)  # against the whole rest's colour it would take the print
    assert cap.sum() > before.sum()


def test_an_end_of_another_colour_is_cut_where_the_colour_changes():
    from segmenter.geometric import _colour_step
    rng = np.random.default_rng(0)
    tf = rng.uniform(0, 1, 2000)
    blue, grey = np.array([40.0, 10.0, -50.0]), np.array([60.0, 0.0, 0.0])  # CIE Lab: a grip and a metal head
    two = np.where((tf < 0.6)[:, None], blue, grey) + rng.normal(0, 2.0, (len(tf), 3))
    assert abs(_colour_step(tf, two) - 0.6) < 0.051
    assert _colour_step(tf, np.tile(grey, (len(tf), 1)) + rng.normal(0, 2.0, (len(tf), 3))) is None  # one colour
    stripes = np.where((np.floor(tf * 10) % 2 == 0)[:, None], blue, grey)  # a striped handle is not two parts
    assert _colour_step(tf, stripes) is None


def test_an_open_pan_seen_from_above_has_no_lid_a_covered_one_has():
    """Points well inside a pan's rim lie at its bottom when it is open, at its top under a lid."""
    from segmenter.geometric import _open_top
    rng = np.random.default_rng(2)
    wall = np.c_[np.full(400, 0.08) + rng.normal(0, 0.002, 400), rng.uniform(0, 1, 400)]  # radial, share of height
    inside = np.c_[rng.uniform(0, 0.04, 200), rng.uniform(0.0, 0.15, 200)]
    lid = np.c_[rng.uniform(0, 0.04, 200), rng.uniform(0.9, 1.0, 200)]
    for points, is_open in ((np.r_[wall, inside], True), (np.r_[wall, lid], False), (wall, False)):
        assert _open_top(points[:, 0], 0.08, points[:, 1]) == is_open
    # Seen lower, no point lies well inside the rim: beyond the axis an open pan shows its far wall's inside, low
    # as well as high; a closed one only its top
    far_inside = np.r_[np.ones(150, bool), np.zeros(250, bool)]
    assert _open_top(wall[:, 0], 0.08, wall[:, 1], far_inside)
    topped = wall[:, 1].copy()
    topped[:150] = rng.uniform(0.9, 1.0, 150)
    assert not _open_top(wall[:, 0], 0.08, topped, far_inside)


def test_a_cap_of_its_own_colour_ends_where_its_colour_does():
    """A thermos's teal cap over the top 15% of a red flask, the knowledge base's share 20%: the cap ends at the
    colour step. One colour at the top, or a step below the knowledge base's share (a spray can's label ending under
    its shoulder), leave the share as it was."""
    from segmenter.geometric import _fitting_colour_cut
    rng = np.random.default_rng(5)
    zf = rng.uniform(0, 1, 4000)
    red, teal = np.array([60.0, 170.0, 150.0]), np.array([140.0, 100.0, 110.0])  # CIE Lab, OpenCV's 8-bit scale
    noise = rng.normal(0, 2.0, (len(zf), 3))
    thermos = np.where((zf >= 0.85)[:, None], teal, red) + noise
    assert abs(_fitting_colour_cut(zf, thermos, 0.2) - 0.15) <= 0.02
    assert _fitting_colour_cut(zf, np.tile(red, (len(zf), 1)) + noise, 0.2) is None
    label_edge = np.where((zf >= 0.7)[:, None], teal, red) + noise
    assert _fitting_colour_cut(zf, label_edge, 0.2) is None


def test_a_protrusions_join_reaches_only_a_few_centimetres_along_the_bodys_side():
    """A spout's points and, touching them, a strip of the body's silhouette side 10 cm long just outside the fitted
    surface: the join takes the strip's first JOIN_HOPS hops, not the whole side."""
    from segmenter.geometric import JOIN_HOPS, _attached
    strip = np.c_[np.zeros(41), np.zeros(41), np.linspace(0.0, 0.10, 41)]  # every 2.5 mm up the side
    spout = np.array([[0.0, 0.0, -0.005]])
    world = np.r_[spout, strip]
    part = np.r_[True, np.zeros(41, bool)]
    joined = _attached(world, part, ~part, hops=JOIN_HOPS)
    assert joined[1:].any() and world[joined, 2].max() <= JOIN_HOPS * 0.008


def test_a_narrow_neck_between_a_colour_change_and_a_width_step_stays_with_the_grip():
    from segmenter.geometric import _neck_between
    rng = np.random.default_rng(3)
    tf = rng.uniform(0, 1, 3000)
    side = rng.uniform(-1, 1, len(tf))  # where across its width each point lies
    scoop = np.where(tf < 0.5, 0.012, np.where(tf < 0.7, 0.004, 0.025)) * side  # grip, metal neck, bowl
    assert _neck_between(tf, scoop, 0.7, 0.5)  # colour changes at 0.5, width at 0.7: the neck lies between
    racket = np.where(tf < 0.3, 0.015, np.where(tf < 0.5, 0.06, 0.13)) * side  # grip, throat widening, head
    assert not _neck_between(tf, racket, 0.5, 0.3)  # the throat is wider than the grip: the colour cut stands
    # The bowl and neck lie 8 mm to one side of the grip's line (the axis fitted through all of it): the neck's
    # distance from the axis is the grip's, its own width is still narrow
    lopsided = np.where(tf < 0.5, 0.012 * side, np.where(tf < 0.7, 0.004 * side, 0.025 * side) + 0.008)
    assert _neck_between(tf, lopsided, 0.7, 0.5)


def test_a_small_end_stays_small_where_the_objects_big_step_lies_far_from_it():
    # A folded umbrella: a 2 cm tip, the canopy over most of the length, a narrow shaft and handle of another colour
    # from 70%. The profile's best step (and the colour's) is the canopy's end, but the tip, 6% of the length in the
    # knowledge base, takes at most END_SHARE_LIMIT times that (without the limit: 70% of the umbrella).
    from segmenter.geometric import END_SHARE_LIMIT
    rng = np.random.default_rng(2)
    t = rng.uniform(0.0, 1.0, 6000)
    half = np.where(t < 0.03, 0.002, np.where(t < 0.7, 0.04, 0.008))
    world = np.c_[t * 0.8, rng.uniform(-1, 1, 6000) * half, np.full(6000, 0.02)]
    colour = np.where((t < 0.7)[:, None], [[50.0, 180.0, 150.0]], [[30.0, 128.0, 128.0]])
    _, end_sel = GeometricSegmenter._long_axis(world, world[:, 2], colour)
    tip = end_sel("near", 0.06)
    assert tip.any() and t[~tip].min() > 0.1 and t[tip].max() <= END_SHARE_LIMIT * 0.06 + 0.01


def test_an_umbrellas_handle_is_the_end_far_from_its_bulk_however_many_pixels_it_has():
    rng = np.random.default_rng(1)
    handle = np.c_[rng.uniform(0.0, 0.25, 4000), rng.uniform(-0.01, 0.01, 4000)]  # near the camera: many pixels
    canopy = np.c_[rng.uniform(0.3, 0.95, 1500), rng.uniform(-0.03, 0.03, 1500)]  # folded, bunched towards the tip
    xy = np.r_[handle, canopy]
    world = np.c_[xy, np.full(len(xy), 0.02)]
    tf, end_sel = GeometricSegmenter._long_axis(world, world[:, 2], np.zeros((len(xy), 3)))
    is_handle = np.arange(len(xy)) < len(handle)
    far, near = end_sel("far", 0.25), end_sel("near", 0.1)
    assert far[is_handle].mean() > 0.9 and not far[~is_handle].any()
    assert not near[is_handle].any() and near[~is_handle].any()


def test_an_umbrellas_handle_starts_past_the_shaft_that_joins_it_to_the_canopy():
    # Folded, lying down: the canopy over 60% of the length, a bare shaft, the straight grip, then the crook curving
    # sideways. The grip is as dark as the canopy (no colour cut) and the crook is the profile's big step.
    rng = np.random.default_rng(3)
    t = rng.uniform(0.0, 1.0, 8000)
    half = np.select([t < 0.6, t < 0.68, t < 0.85], [0.03, 0.004, 0.012], 0.04)
    height = np.select([t < 0.6, t < 0.68, t < 0.85], [0.04, 0.01, 0.025], 0.03)
    world = np.c_[t * 0.8, rng.uniform(-1, 1, len(t)) * half, height]
    _, end_sel = GeometricSegmenter._long_axis(world, height, np.zeros((len(t), 3)))
    handle = end_sel("far", 0.25)
    grip = (t >= 0.69) & (t < 0.85)
    assert handle[grip].mean() > 0.95 and handle[t >= 0.85].all() and not handle[t < 0.6].any()


def test_a_thick_section_between_parts_taken_before_follows_its_colour_into_its_taper():
    from segmenter.geometric import _thick_section
    tf = np.linspace(0, 1, 2000)
    # A folded umbrella: its tip (taken), the canopy tapering from its middle to the tip, a short steel shaft and the
    # crook (taken), taller than the canopy and of its colour.
    height = np.select([tf < 0.04, tf < 0.7, tf < 0.72], [0.005, np.interp(tf, [0.04, 0.5, 0.7], [0.015, 0.05, 0.045]),
                                                          0.01], 0.065)
    fabric, steel = np.array([30.0, 130.0, 120.0]), np.array([110.0, 128.0, 128.0])
    colour = np.where(((tf >= 0.7) & (tf < 0.72))[:, None], steel, fabric)
    free = (tf >= 0.04) & (tf < 0.72)
    canopy = (tf >= 0.04) & (tf < 0.7)
    got = _thick_section(tf, height, colour, free)
    assert got[canopy & (tf >= 0.1)].all() and not got[(tf >= 0.7) & (tf < 0.72)].any()
    # nothing taken beside it and no stretch of another colour (a rolling pin's wood): thickness alone decides
    pin = np.where((tf > 0.25) & (tf < 0.75), 0.06, 0.03)
    assert (_thick_section(tf, pin, np.tile(fabric, (len(tf), 1))) == _thick_section(tf, pin)).all()


def test_a_front_rim_seen_over_a_quarter_turn_is_the_bowls_and_the_handle_beyond_its_lip_is_the_handle():
    # A colander seen from the front: its flared rim sticks out of the cylinder fitted lower down over 80° only, and
    # a side handle joins it; the rim lies on one circle round the axis, the handle does not.
    rng = np.random.default_rng(6)
    angle = np.radians(rng.uniform(-40, 40, 600))
    lip = 0.10 + rng.normal(0, 0.0008, 600)
    rim = np.c_[lip * np.cos(angle), lip * np.sin(angle), np.full(600, 0.095)]
    r = rng.uniform(0.10, 0.135, 150)
    handle = np.c_[r * np.cos(np.radians(30)), r * np.sin(np.radians(30)) + rng.uniform(-0.006, 0.006, 150),
                   np.full(150, 0.095)]
    world = np.r_[rim, handle]
    zf = np.full(len(world), 0.95)
    reach = np.linalg.norm(world[:, :2], axis=1)
    around = np.arctan2(world[:, 1], world[:, 0])
    is_handle = np.arange(len(world)) >= 600
    sel, on_rim = GeometricSegmenter._protrusion("all", world, zf, reach, np.ones(len(world), bool), None, None,
                                                 around, np.zeros(2))
    assert not sel[~is_handle].any() and sel[is_handle & (reach > 0.11)].all()
    assert on_rim[~is_handle].all()


def test_a_forks_tines_start_where_it_widens_and_its_steel_neck_stays_with_the_handle():
    # A fork seen from above: a plastic grip, then steel: a neck flaring from 8 to 22 mm, then the tines, 24 mm wide.
    # The colour changes where the neck starts; the knowledge base's `cut: width` keeps the cut at the tines.
    rng = np.random.default_rng(7)
    t = rng.uniform(0.0, 1.0, 6000)
    half = np.select([t < 0.55, t < 0.75], [0.006, np.interp(t, [0.55, 0.75], [0.004, 0.011])], 0.012)
    world = np.c_[t * 0.18, rng.uniform(-1, 1, len(t)) * half, np.full(len(t), 0.004)]
    colour = np.where((t < 0.55)[:, None], [[60.0, 170.0, 150.0]], [[160.0, 128.0, 128.0]])
    _, end_sel = GeometricSegmenter._long_axis(world, world[:, 2], colour)
    neck, tines = (t >= 0.58) & (t < 0.68), t >= 0.78
    assert end_sel("wider", 0.3)[neck].all()  # by default the cut moves to the colour change
    by_width = end_sel("wider", 0.3, by_colour=False)
    assert by_width[tines].mean() > 0.95 and not by_width[neck].any()
    from ovalgrasp.knowledge import load_knowledge_base
    assert load_knowledge_base().objects["fork"].parts["tines"].rule == {"end": ["wider", 0.3], "cut": "width"}


def test_a_labels_elliptic_edges_leave_the_shoulder_and_the_foot_to_the_container():
    from segmenter.geometric import _label_heights
    H, W = 60, 40
    rows, cols = np.mgrid[0:H, 0:W].astype(float)
    sag = 6 * (1 - ((cols - 20) / 20) ** 2)  # seen from above, a circle's front arc sags most at the middle
    height = 0.8 - (rows - 10 - sag) / H  # the side's share of the height: the label's top edge at 0.8
    label = (rows >= 10 + sag) & (rows <= 40 + sag)  # the label between two such arcs
    band = np.zeros((H, W), bool)
    band[10:47] = True  # the label's rows, as a row-wise band finds them: both arcs' whole span
    got = _label_heights(band, height.astype(np.float32))
    assert (got & label).sum() / label.sum() > 0.9
    shoulder, foot = band & (rows < 10 + sag), band & (rows > 40 + sag)
    assert (got & shoulder).sum() < 0.5 * shoulder.sum() and (got & foot).sum() < 0.5 * foot.sum()  # row bands: all
    assert np.array_equal(_label_heights(band, np.full((H, W), np.nan, np.float32)), band)  # no heights: as found


def test_the_container_showing_through_a_labels_top_edge_goes_back_but_the_labels_own_stripes_stay():
    import cv2
    from segmenter.geometric import _container_at_edges
    H, W = 80, 40
    rows, cols = np.mgrid[0:H, 0:W].astype(float)
    sag = 8 * (1 - ((cols - 20) / 20) ** 2)  # the label's top edge, an arc sagging most at the middle
    rgb = np.zeros((H, W, 3), np.uint8)
    rgb[:] = (200, 40, 40)  # a red container, shaded darker towards its foot
    rgb[..., 0] = np.clip(200 - rows, 0, 255).astype(np.uint8)
    label = (rows >= 20 + sag) & (rows < 60)
    rgb[label] = (230, 230, 220)
    stripe = label & (rows < 23 + sag)  # the label's own edge stripe, blue
    rgb[stripe] = (40, 60, 200)
    lab = cv2.cvtColor(rgb, cv2.COLOR_RGB2LAB).astype(np.float32)
    obj = np.ones((H, W), bool)
    band = np.zeros((H, W), bool)
    band[20:60] = True  # as a row-wise band finds it: the arc's whole span, the container's shoulder in its first rows
    got = _container_at_edges(band, lab, obj)
    shoulder = band & ~label
    assert not (got & shoulder).any() and got[label].all() and got[stripe].all()
    plain = np.full_like(lab, lab[70, 20])  # nothing of another colour: the band as found
    assert np.array_equal(_container_at_edges(band, plain, obj), band)


def _gable_carton(cap: bool):
    """Points 2 mm apart on a gable-topped carton 7 cm wide: its front face, two 45° roof slopes, the ridge's fin
    and (optionally) a round cap 2.4 cm wide standing 1.5 cm out of the front slope; and which points are the cap's."""
    g = np.arange(0.0, 0.0701, 0.002)
    xs, zs = np.meshgrid(g, np.arange(0.0, 0.2, 0.002))
    front = np.c_[xs.ravel(), np.zeros(xs.size), zs.ravel()]
    xr, tr = np.meshgrid(g, np.arange(0.0, 0.035, 0.002))
    near = np.c_[xr.ravel(), tr.ravel(), 0.2 + tr.ravel()]  # up to the ridge at y = 3.5 cm
    far = np.c_[xr.ravel(), 0.07 - tr.ravel(), 0.2 + tr.ravel()]
    xf, zf = np.meshgrid(g, np.arange(0.235, 0.247, 0.002))
    fin = np.c_[xf.ravel(), np.full(xf.size, 0.035), zf.ravel()]
    parts = [front, near, far, fin]
    if cap:
        n = np.array([0.0, -1.0, 1.0]) / np.sqrt(2)  # the front slope's outward normal
        u, v = np.array([1.0, 0.0, 0.0]), np.cross(n, [1.0, 0.0, 0.0])
        base = np.array([0.035, 0.015, 0.215])
        angle = np.linspace(0, 2 * np.pi, 40, endpoint=False)
        r, a = np.meshgrid(np.arange(0.0, 0.0121, 0.002), angle)
        ring = np.cos(a.ravel())[:, None] * u + np.sin(a.ravel())[:, None] * v
        disc = base + 0.015 * n + r.ravel()[:, None] * ring
        h, a = np.meshgrid(np.arange(0.0, 0.0151, 0.002), angle)
        side = base + h.ravel()[:, None] * n + 0.012 * (np.cos(a.ravel())[:, None] * u + np.sin(a.ravel())[:, None] * v)
        parts.append(np.r_[disc, side])
    world = np.concatenate(parts)
    is_cap = np.zeros(len(world), bool)
    if cap:
        is_cap[-len(parts[-1]):] = True
    return world, is_cap


@pytest.mark.parametrize("cap", [True, False], ids=["cap", "no cap"])
def test_a_cap_on_a_sloping_top_is_the_round_bump_not_the_ridge_or_the_edges(cap):
    from segmenter.geometric import _bump
    world, is_cap = _gable_carton(cap)
    zf = (world[:, 2] - world[:, 2].min()) / np.ptp(world[:, 2])
    got = _bump(world, zf, 0.5)
    if cap:
        assert (got & is_cap).sum() > 0.5 * is_cap.sum() and (got & ~is_cap).sum() <= 0.05 * got.sum()
    else:
        assert not got.any()  # the ridge's fin and the box's edges stand out too, but are long


def test_a_knob_reaches_down_to_where_the_lid_widens():
    # A lid knob 2.4 cm wide over the top 14% of the height, on a lid 9 cm wide: the knowledge base's 8% grows to
    # the knob's 14%; a top with no step (a lid as wide all the way down) keeps the 8%.
    zf = np.linspace(0.5, 1.0, 2000)
    half = np.where(zf > 0.86, 0.012, 0.045)
    lateral = np.concatenate([-half, half])
    assert GeometricSegmenter._knob_depth(lateral, np.concatenate([zf, zf]), 0.08) == pytest.approx(0.14, abs=0.011)
    flat = np.concatenate([-np.full_like(zf, 0.045), np.full_like(zf, 0.045)])
    assert GeometricSegmenter._knob_depth(flat, np.concatenate([zf, zf]), 0.08) == 0.08


@pytest.mark.parametrize("spread", ["one above the other", "side by side"])
def test_tongs_pincers_are_the_bigger_end_whichever_way_their_arms_spread(spread):
    rng = np.random.default_rng(3)
    t = rng.uniform(0.0, 0.26, 6000)
    grows = np.clip((t - 0.15) / 0.11, 0, 1)  # the arms part towards the pincers, from 0.15 m on
    width = 0.02 + (0.04 * grows if spread == "side by side" else 0)
    height = 0.008 + (0.05 * grows if spread == "one above the other" else 0)
    world = np.c_[t, rng.uniform(-0.5, 0.5, len(t)) * width, rng.uniform(0, 1, len(t)) * height]
    tf, end_sel = GeometricSegmenter._long_axis(world, world[:, 2], np.zeros((len(t), 3)))
    pincers = end_sel("bigger", 0.3)
    assert pincers[t > 0.22].mean() > 0.95 and not pincers[t < 0.12].any()


def test_a_flared_rim_round_the_body_is_not_a_handle_but_what_sticks_out_of_it_is():
    rng = np.random.default_rng(2)
    t = rng.uniform(0, 2 * np.pi, 3000)
    rim = np.c_[0.12 * np.cos(t), 0.12 * np.sin(t), rng.uniform(0.09, 0.1, len(t))]  # all round a colander's top
    lugs = []
    for side in (0.0, np.pi):  # two handles on the rim, 2-4 cm out
        r, a = rng.uniform(0.125, 0.15, 150), side + rng.uniform(-0.12, 0.12, 150)
        lugs.append(np.c_[r * np.cos(a), r * np.sin(a), rng.uniform(0.09, 0.1, 150)])
    world = np.r_[rim, *lugs]
    is_lug = np.arange(len(world)) >= len(rim)
    axis = np.array([0.01, 0.0])  # the body's axis, fitted on the flaring wall lower down, a little off
    reach = np.linalg.norm(world[:, :2] - axis, axis=1)
    around = np.arctan2(world[:, 1] - axis[1], world[:, 0] - axis[0])
    zf, everything = np.ones(len(world)), np.ones(len(world), bool)
    plain, _ = GeometricSegmenter._protrusion("all", world, zf, reach, everything)
    assert plain[~is_lug].all()  # without the angles the whole ring is one protruding "handle"
    lugs_only, rim_points = GeometricSegmenter._protrusion("all", world, zf, reach, everything, around=around)
    assert lugs_only[is_lug].mean() > 0.6 and lugs_only[~is_lug].mean() < 0.02
    assert rim_points[~is_lug].mean() > 0.95 and not (rim_points & lugs_only).any()


def test_an_object_cut_in_two_by_a_nearer_one_is_joined_across_it():
    from scipy.spatial import cKDTree

    from segmenter.geometric import _hidden_between
    # a row of points: cluster 0 (u 0-39), an occluder 2 (u 40-79), cluster 1 (u 80-119)
    u = np.arange(120)
    pixels = np.c_[u, np.full(120, 50)]
    labels = np.where(u < 40, 0, np.where(u < 80, 2, 1))
    every = cKDTree(pixels.astype(np.float32))
    far = np.where(labels == 2, 0.6, 1.0)  # the occluder nearer the camera
    assert _hidden_between(0, 1, labels, pixels, far, every)
    behind = np.where(labels == 2, 1.4, 1.0)  # the same cluster behind them hides nothing
    assert not _hidden_between(0, 1, labels, pixels, behind, every)


def _side_of_colours(rows_rgb: list[tuple[int, tuple[int, int, int]]]) -> tuple[np.ndarray, np.ndarray]:
    """An upright side 40 px wide, its rows painted in runs: [(rows, rgb), ...] top to bottom; (lab, side)."""
    import cv2
    height = sum(n for n, _ in rows_rgb)
    rgb = np.zeros((height + 20, 80, 3), np.uint8)
    side = np.zeros(rgb.shape[:2], bool)
    side[10:10 + height, 20:60] = True
    row = 10
    for n, colour in rows_rgb:
        rgb[row:row + n, 20:60] = colour
        row += n
    return cv2.cvtColor(rgb, cv2.COLOR_RGB2LAB).astype(np.float32), side


def test_a_label_is_the_band_of_its_own_colour_with_the_container_above_and_below():
    from segmenter.geometric import _colour_band
    lab, side = _side_of_colours([(30, (230, 200, 40)), (40, (40, 90, 200)), (30, (230, 200, 40))])
    rows = _colour_band(lab, side)
    assert rows is not None and rows[42:78].all() and not rows[:38].any() and not rows[82:].any()


def test_a_label_of_several_colours_is_found_whole():
    """A red label between teal stripes on a white jar: the red alone sets itself apart best, and the label goes on
    through the stripes next to it, which are unlike the container too."""
    from segmenter.geometric import _colour_band
    white, teal, red = (235, 235, 230), (30, 150, 150), (200, 40, 50)
    lab, side = _side_of_colours([(25, white), (5, teal), (12, red), (4, teal), (25, red), (5, teal), (24, white)])
    rows = _colour_band(lab, side)
    assert rows is not None and rows[36:85].all() and not rows[:34].any() and not rows[87:].any()


def test_a_label_reaches_up_and_down_its_curving_edges_and_edge_stripes_but_not_the_lid():
    """Seen from above at a slant a label's edges are ellipses: at the silhouette's sides it lies above and below the
    rows of its middle, and its tan edge stripes differ from its blue. Grown column by column from its middle band,
    it takes both and stops at the grey glass; a lid of the stripes' colour, not on the side, stays out."""
    from segmenter.geometric import _label_columns, _lab
    H, W = 90, 60
    grey, blue, tan = (185, 195, 200), (30, 50, 120), (200, 160, 90)
    rgb = np.zeros((H, W, 3), np.uint8)
    side = np.zeros((H, W), bool)
    side[15:85, 10:50] = True
    rgb[side] = grey
    rgb[5:15, 10:50] = tan  # the lid
    truth = np.zeros((H, W), bool)
    for x in range(10, 50):
        sag = int(round(6 * (1 - ((x - 29.5) / 20) ** 2)))  # the edges lie lowest in the middle
        top, bottom = 30 + sag, 62 + sag
        truth[top:bottom, x] = True
        rgb[top:bottom, x] = blue
        rgb[top:top + 3, x] = rgb[bottom - 3:bottom, x] = tan
    band = truth.copy()
    band[:40] = band[64:] = False  # rows that only the label's middle colour fills
    grown = _label_columns(band, _lab(rgb), side)
    assert (grown & truth).sum() >= 0.97 * truth.sum()
    assert (grown & ~truth).sum() <= 0.02 * truth.sum() and not grown[:15].any()


def test_a_lid_above_a_shoulder_of_the_containers_colour_does_not_make_that_shoulder_the_label(tmp_path):
    # Unseen-family jars (seeds no suite uses): lid, a shoulder of the jar's colour, the label, the jar's foot. With
    # the lid's rows in the search, the shoulder was a band with "the container" (lid above, the rest below) round it:
    # the label (0.97 and 0.12 of it covered on two of these) and the body taken out of it (0.76, 0.37).
    from sim.suite import unseen_scene, write_scene
    from sim.world import World
    seg = GeometricSegmenter()
    body_cover, label_cover = [], []
    for seed in (104, 105, 109):
        world = World(unseen_scene(f"jar-{seed}", "single", "jar", seed))
        write_scene(tmp_path / str(seed), world, world.render(), depth_noise=True, seed=1)
        world.close()
        s = load_scene(tmp_path / str(seed))
        body, label = seg.segment(Frame(s.rgb, s.depth, s.intrinsics, s.T_world_cam), "jar", ["body"], ["label"]).parts
        assert body.found and label.found
        for part, mask, out in ((body, s.part_mask(0, "body"), body_cover), (label, s.part_mask(0, "label"), label_cover)):
            out.append((part.mask & mask).sum() / mask.sum())
    assert np.mean(body_cover) >= 0.9 and np.mean(label_cover) >= 0.9, (body_cover, label_cover)


def test_a_glass_jars_own_texture_does_not_make_its_whole_side_the_label():
    """Print-like texture over the whole side (a glass jar's contents and reflections) and an orange label with
    print in its middle: the printed rows run far past the label's colour band (2.5 times its rows), so the label
    is the band, not every row the texture covers."""
    import cv2
    from ovalgrasp.knowledge import load_knowledge_base
    from segmenter.geometric import _lab
    rng = np.random.default_rng(0)
    rgb = np.zeros((140, 80, 3), np.uint8)
    rgb[20:120, 20:60] = rng.integers(120, 230, (100, 40, 1))  # grey glass with texture
    rgb[60:100, 20:60] = (230, 120, 40)  # the label, with its print
    rgb[60:100, 20:60][rng.random((40, 40)) < 0.2] = (40, 30, 30)
    obj = np.zeros(rgb.shape[:2], bool)
    obj[20:120, 20:60] = True
    rows, cols = np.nonzero(obj)
    pix = np.column_stack([cols, rows])
    zf = 1.0 - (rows - 20) / 100.0
    out = {"body": obj.copy(), "lid": np.zeros_like(obj)}
    info = load_knowledge_base().objects["jar"]
    GeometricSegmenter._visual_parts(info, rgb, _lab(rgb), obj, out, obj.copy(), pix, zf)
    label_rows = np.nonzero(out["label"].any(axis=1))[0]
    assert 55 <= label_rows.min() <= 62 and 98 <= label_rows.max() <= 105, (label_rows.min(), label_rows.max())
    assert out["body"][25:55].any(axis=1).all() and out["body"][105:115].any(axis=1).all()  # the glass stays body


@pytest.mark.parametrize("runs", [
    [(100, (200, 60, 60))],  # a plain side
    [(25, (250, 250, 250)), (25, (215, 215, 215)), (25, (180, 180, 180)), (25, (150, 150, 150))],  # lit from above
    [(45, (230, 200, 40)), (10, (40, 90, 200)), (45, (230, 200, 40))],  # a stripe, not a label
    [(30, (240, 140, 30)), (40, (40, 90, 200)), (30, (240, 240, 240))],  # two-tone: no one container colour round it
], ids=["plain", "shaded", "stripe", "two-tone"])
def test_no_label_band_on_sides_without_one(runs):
    from segmenter.geometric import _colour_band
    assert _colour_band(*_side_of_colours(runs)) is None


@pytest.mark.parametrize("top, expected", [("nozzle", 0.06), ("shoulder", 0.116), ("lid", 0.22)])
def test_a_fitting_on_a_neck_takes_only_the_narrow_top(top, expected):
    # An upright side seen across: a 6 cm body; a 1.5 cm nozzle over the top 6% of the height, or the same
    # nozzle above a shoulder tapering over the next 14% (narrower than NECK_RATIO of the body above 88.4%: the
    # fitting's); or a lid as wide as the body (nothing narrow on top: the knowledge base's 22% stays).
    zf = np.linspace(0.0, 1.0, 2000)
    half = np.full_like(zf, 0.03)
    if top in ("nozzle", "shoulder"):
        half[zf > 0.94] = 0.0075
    if top == "shoulder":
        shoulder = (zf > 0.8) & (zf <= 0.94)
        half[shoulder] = 0.03 - 0.02 * (zf[shoulder] - 0.8) / 0.14
    lateral = np.concatenate([-half, half])
    found = GeometricSegmenter._narrow_top(lateral, np.concatenate([zf, zf]), 0.03, 0.22)
    assert found == pytest.approx(expected, abs=0.021)


def test_an_arching_handle_is_found_over_the_top_and_down_the_side(tmp_path):
    # Watering cans of the unseen family (seeds no suite uses): the handle arches from the tank's top over to a
    # side. The top rule it replaced covered 0.78 of it on these scenes (the side of the arch was body). Precision
    # 0.58 while the filler neck rising above the tank's top counted as arch (0.77 since: only the crown round the
    # axis is).
    from sim.suite import unseen_scene, write_scene
    from sim.world import World
    seg = GeometricSegmenter()
    coverage, precision = [], []
    for seed in (100, 101, 102, 103):
        world = World(unseen_scene(f"arch-{seed}", "single", "watering can", seed))
        write_scene(tmp_path / str(seed), world, world.render(), depth_noise=True, seed=1)
        world.close()
        s = load_scene(tmp_path / str(seed))
        handle = seg.segment(Frame(s.rgb, s.depth, s.intrinsics, s.T_world_cam), "watering can", ["handle"],
                             ["spout"]).parts[0]
        assert handle.found
        truth = s.part_mask(0, "handle")
        coverage.append((handle.mask & truth).sum() / truth.sum())
        precision.append((handle.mask & truth).sum() / handle.mask.sum())
    assert np.mean(coverage) >= 0.82 and np.mean(precision) >= 0.7, (coverage, precision)


def test_a_wall_seen_all_round_its_axis_is_one_seen_from_above():
    """Seen from above a pan's wall lies on its circle all round; seen from the side only the near half does, and a
    top's ring (a shoulder, high up) going all round does not count."""
    from segmenter.geometric import _walls_round
    rng = np.random.default_rng(0)
    angle = rng.uniform(-np.pi, np.pi, 600)
    radial = 0.08 + rng.normal(0, 0.002, 600)
    low = rng.uniform(0.15, 0.6, 600)
    assert _walls_round(radial, 0.08, low, angle)
    near_half = np.abs(angle) < np.pi / 2
    high = rng.uniform(0.7, 0.85, 600)  # the top's ring
    side = np.where(near_half, low, high)
    assert not _walls_round(radial, 0.08, side, angle)
    assert not _walls_round(radial + 0.03, 0.08, low, angle)  # nothing on the fitted circle
    # Limbs crossing a circle fitted to a body go round it, but most points at those heights lie off it
    limbs = np.r_[radial[:150], rng.uniform(0.0, 0.2, 450)]
    assert not _walls_round(limbs, 0.08, low, angle)


def test_a_pans_handle_seen_from_above_without_a_pose_stops_at_its_wall(tmp_path):
    # Top-down 1280×720 RealSense-like frames, no camera pose, of the unseen family's saucepans (seeds no suite
    # uses). The fitted circle disagreed with the width across the view (a ring's thick part), so protrusions were
    # measured across the view and the wall beside the handle's root was handle: precision 0.64 and 0.71 on two of
    # these (mean 0.81 over the four), 0.88 since the wall seen all round the axis keeps the circle.
    from sim.suite import unseen_scene, write_scene
    from sim.world import World
    seg = GeometricSegmenter()
    coverage, precision = [], []
    for seed in (104, 105, 106, 107):
        world = World(unseen_scene(f"pan-{seed}", "topdown", "saucepan", seed))
        write_scene(tmp_path / str(seed), world, world.render(), depth_noise=True, seed=1, sensor="realsense-d4xx")
        world.close()
        s = load_scene(tmp_path / str(seed))
        handle = seg.segment(Frame(s.rgb, s.depth, s.intrinsics, None), "saucepan", ["handle"], ["body"]).parts[0]
        assert handle.found
        truth = s.part_mask(0, "handle")
        coverage.append((handle.mask & truth).sum() / truth.sum())
        precision.append((handle.mask & truth).sum() / handle.mask.sum())
    assert np.mean(coverage) >= 0.88 and np.mean(precision) >= 0.85, (coverage, precision)


def test_a_pizza_cutters_shank_is_its_handles_where_a_box_hides_its_grip(tmp_path):
    # An unseen-family clutter scene as the suite builds it (seed 7: not the frozen one), its grip's end hidden by a
    # box. A "guard" part (the wider half less the wheel) took the steel shank there, though most cutters have no
    # guard: 0.79 of the handle covered with it, 0.90 without.
    import zlib

    from sim.evaluate import target_hint
    from sim.suite import build_unseen_scene, write_scene
    from sim.tasks_unseen import UNSEEN_TASKS
    scene_id = "clutter-06-pizza_cutter"
    world, render, _, _ = build_unseen_scene(scene_id, "clutter", "pizza cutter", UNSEEN_TASKS["pizza cutter"][0],
                                             7 * 100003 + zlib.crc32(scene_id.encode()) % 100000)
    write_scene(tmp_path / "s", world, render, depth_noise=True, seed=7)
    world.close()
    s = load_scene(tmp_path / "s")
    handle = GeometricSegmenter().segment(Frame(s.rgb, s.depth, s.intrinsics, s.T_world_cam), "pizza cutter",
                                          ["handle"], ["wheel"], target=target_hint(s, 0, "point")).parts[0]
    truth = s.part_mask(0, "handle")
    assert handle.found and (handle.mask & truth).sum() / truth.sum() >= 0.85


def test_a_hairbrushs_head_is_measured_on_its_types_length_where_its_handle_goes_on_behind_a_bottle(tmp_path):
    # Unseen-family clutter scenes as the suites of seeds 5 and 6 build them (tuning seeds): the handle hidden behind
    # a bottle, the head and a stub of handle in view. The head's share of the length (half) was taken of what is
    # seen, and half the head became handle: 0.73 and 0.61 of it covered; of the type's shortest length, 0.99.
    import zlib

    from sim.evaluate import target_hint
    from sim.suite import build_unseen_scene, write_scene
    from sim.tasks_unseen import UNSEEN_TASKS
    scene_id = "clutter-02-hairbrush"
    for seed in (5, 6):
        world, render, _, _ = build_unseen_scene(scene_id, "clutter", "hairbrush", UNSEEN_TASKS["hairbrush"][2],
                                                 seed * 100003 + zlib.crc32(scene_id.encode()) % 100000)
        write_scene(tmp_path / str(seed), world, render, depth_noise=True, seed=seed)
        world.close()
        s = load_scene(tmp_path / str(seed))
        head = GeometricSegmenter().segment(Frame(s.rgb, s.depth, s.intrinsics, s.T_world_cam), "hairbrush",
                                            ["head"], ["handle", "bristles"], target=target_hint(s, 0, "point")).parts[0]
        truth = s.part_mask(0, "head")
        assert head.found and (head.mask & truth).sum() / truth.sum() >= 0.9, seed


def test_an_end_goes_on_behind_something_only_where_something_nearer_borders_it():
    from segmenter.geometric import _end_hidden
    depth = np.full((60, 80), 1.0, np.float32)
    obj = np.zeros((60, 80), bool)
    obj[28:32, 10:50] = True  # a handle lying across the view, 1 m away
    depth[obj] = 0.95
    end = obj & (np.arange(80) >= 42)[None]
    assert not _end_hidden(depth, end, obj)  # the table beyond it
    depth[20:40, 50:60] = 0.6  # a bottle in front, where the handle stops
    assert _end_hidden(depth, end, obj)
    assert not _end_hidden(depth, obj & (np.arange(80) < 18)[None], obj)  # its other end is free


def test_what_lies_outside_the_wall_is_read_off_the_circle_most_of_it_lies_on_unless_that_is_smaller_than_the_fit():
    rng = np.random.default_rng(3)
    a = rng.uniform(-np.pi / 2, np.pi / 2, 800)  # the half of the wall in view
    wall = np.c_[0.07 * np.cos(a), 0.07 * np.sin(a), rng.uniform(0, 0.2, 800)]
    grip = np.c_[np.full(60, -0.1), rng.uniform(-0.01, 0.01, 60), rng.uniform(0.05, 0.15, 60)]  # 3 cm behind it
    world = np.r_[wall, grip]
    zf = world[:, 2] / 0.2
    outside = GeometricSegmenter._outside_wall(world, zf, fitted_radius=0.045)  # a shrunk fit
    assert outside[800:].mean() > 0.9 and outside[:800].mean() < 0.05
    assert not GeometricSegmenter._outside_wall(world, zf, fitted_radius=0.09).any()


def test_an_arching_handle_coming_down_the_tanks_back_is_found_where_it_merges_with_the_tank_in_the_image(tmp_path):
    # Two unseen-family scenes as the suites of seeds 3 and 7 build them (tuning seeds): the grip comes down right
    # behind the tank, one silhouette with it, and the tank's fitted circle (shrunk by its top's points) left it
    # inside the body: 0.55 and 0.53 of the handle covered; measured against the circle most of the tank's middle
    # heights lie on, 0.86 and 0.83.
    import zlib

    from sim.suite import build_unseen_scene, write_scene
    from sim.tasks_unseen import UNSEEN_TASKS
    seg = GeometricSegmenter()
    coverage = []
    for seed, scene_id, task in ((3, "single-06-watering_can-0", 0), (7, "single-07-watering_can-1", 1)):
        world, render, used, _ = build_unseen_scene(scene_id, "single", "watering can", UNSEEN_TASKS["watering can"][task],
                                                    seed * 100003 + zlib.crc32(scene_id.encode()) % 100000)
        write_scene(tmp_path / scene_id, world, render, True, used)
        world.close()
        s = load_scene(tmp_path / scene_id)
        handle = seg.segment(Frame(s.rgb, s.depth, s.intrinsics, s.T_world_cam), "watering can", ["handle"],
                             ["spout"]).parts[0]
        truth = s.part_mask(0, "handle")
        coverage.append((handle.mask & truth).sum() / truth.sum())
    assert min(coverage) >= 0.8, coverage


def test_confidence_is_lower_for_types_the_suite_did_not_tune():
    from ovalgrasp.knowledge import load_knowledge_base
    from segmenter.calibration import fit
    kb = load_knowledge_base()
    assert kb.objects["mug"].suite_tuned and not kb.objects["watering can"].suite_tuned
    # 80% of a tuned type's masks right, 50% of the others', at the same evidence
    parts = [("core", 400, True, k % 5 != 0) for k in range(100)] + [("core", 400, False, k % 2 == 0)
                                                                       for k in range(100)]
    objects = [(1.0, True, True), (1.0, False, False)] * 20
    c = fit(parts, objects, "synthetic")
    assert c.part_untuned_offset < 0
    assert c.part("core", 400) == pytest.approx(0.8, abs=0.03)
    assert c.part("core", 400, tuned=False) == pytest.approx(0.5, abs=0.03)


def test_a_cut_placed_along_the_length_says_how_uncertain_its_edge_is(kettle, suite_dir):
    """A knife's handle ends where a length rule cuts it: the masks carry how far that edge may be off (a share of
    the knife's length in pixels); the kettle's parts come from its shape and are as drawn."""
    from segmenter.geometric import EDGE_SHARE
    s = load_scene(suite_dir / "scenes" / "single-02-knife")
    seg = GeometricSegmenter().segment(Frame(s.rgb, s.depth, s.intrinsics, s.T_world_cam), "knife", ["handle"],
                                       ["blade"])
    v, u = np.nonzero(s.object_mask(0))
    length = float(np.hypot(np.ptp(u), np.ptp(v)))
    for part in seg.parts:
        assert part.found and 0.6 * EDGE_SHARE * length <= part.edge_px <= 1.1 * EDGE_SHARE * length
    kettle_seg = GeometricSegmenter().segment(kettle[1], "kettle", ["handle"], ["spout"])
    assert all(p.edge_px == 0.0 for p in kettle_seg.parts)


def test_a_blurred_barcode_is_found_and_a_side_face_between_two_edges_is_no_barcode():
    # A carton at 640×480 from a robot's head: its barcode's bars a pixel wide or less, averaged over the sensor's
    # pixels (edges too weak for the sharp-bar search), and its side face a 5-pixel stripe between two strong edges
    # at the silhouette.
    import cv2
    from segmenter.geometric import _code_mask
    rng = np.random.default_rng(4)
    gray = np.full((120, 180), 40, np.uint8)  # the background
    gray[10:110, 20:120] = 200  # the front face
    gray[10:110, 120:126] = 250  # the side face, lit
    obj = np.zeros(gray.shape, bool)
    obj[10:110, 20:126] = True
    fine = np.full((100, 128), 200, np.uint8)  # the code, 4x finer than the sensor
    x, dark = 0, True
    while x < 128:
        w = int(rng.integers(2, 7))
        fine[:, x:x + w] = 160 if dark else 200  # printed grey on the carton's white, dimly lit
        x, dark = x + w, not dark
    gray[70:95, 40:72] = cv2.resize(fine, (32, 25), interpolation=cv2.INTER_AREA)
    rgb = np.repeat(gray[..., None], 3, axis=2)
    found = _code_mask(rgb, gray, obj)
    code = np.zeros_like(obj)
    code[70:95, 40:72] = True
    assert (found & code).sum() >= 0.6 * code.sum() and not found[:, 115:].any()


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_colour_distances_are_numpys_norm_to_the_bit(dtype):
    """The segmenter's per-pixel colour distance (faster) answers np.linalg.norm(image - colour, axis=2) exactly:
    the masks cut by it stay the same."""
    from segmenter.geometric import _colour_distance
    rng = np.random.default_rng(3)
    image = (rng.random((97, 131, 3)) * 100).astype(dtype)
    colour = np.median(image[:20, :20].reshape(-1, 3), axis=0)
    assert np.array_equal(_colour_distance(image, colour), np.linalg.norm(image - colour, axis=2))
    assert _colour_distance(image, colour).dtype == np.linalg.norm(image - colour, axis=2).dtype
