"""Open-vocabulary part segmenters on Hugging Face transformers: OWLv2 + SAM, Grounding DINO + SAM, CLIPSeg.

Each request asks for the object and its parts as phrases ("kettle", "kettle handle", ...). All
phrases of all requests in a batch go through one forward pass of the detector (or CLIPSeg); SAM
then turns each phrase's best box into a mask. Parts are clipped to the object's mask when the object
was found (a part lies on its object). Confidence is the detector's score for that phrase, in [0,1];
below `threshold` the phrase is "not found". Models load from a model id or a local folder; half
precision on CUDA. Weights are never downloaded at run time unless the caller allows it.
"""
from __future__ import annotations

import logging
from dataclasses import dataclass

import cv2
import numpy as np

from ovalgrasp.types import MIN_PART_PIXELS, Frame, PartMask, Segmentation, SegmentRequest, TargetHint

log = logging.getLogger(__name__)


@dataclass
class PhraseResult:
    mask: np.ndarray | None  # (H,W) bool
    score: float


def _torch_setup(device: str, half: bool | None):
    import torch
    dtype = torch.float16 if (device.startswith("cuda") if half is None else half) else torch.float32
    return torch, dtype


def _load(cls, path: str, allow_download: bool, **kwargs):
    from huggingface_hub.errors import HFValidationError
    try:
        return cls.from_pretrained(path, local_files_only=not allow_download, **kwargs)
    except (OSError, HFValidationError) as exc:
        raise RuntimeError(f"cannot load {path!r} ({cls.__name__}): {exc}; point the setting at a local folder "
                           "holding the model, or allow downloads") from None


def assemble(request: SegmentRequest, results: list[PhraseResult], threshold: float) -> Segmentation:
    """Per-phrase results → the Segmentation contract (object first, then parts in request order)."""
    obj = results[0]
    hint = request.target
    if hint is not None and (hint.mask is not None or hint.box is not None):  # the hint's region is the object
        region = hint.region(request.frame.rgb.shape[:2])
        mask = region if hint.mask is not None or obj.mask is None or not (obj.mask & region).any() else obj.mask & region
        obj = PhraseResult(mask, 1.0)
    found_object = obj.mask is not None and obj.score >= threshold and obj.mask.any()
    object_part = PartMask(request.object_name, "object", bool(found_object), round(obj.score, 4) if found_object else 0.0,
                           obj.mask if found_object else None)
    seg = Segmentation(object_part)
    clip = cv2.dilate(obj.mask.astype(np.uint8), np.ones((5, 5), np.uint8)) > 0 if found_object else None
    for (name, role), r in zip(request.roles(), results[1:]):
        mask = r.mask if r.mask is not None and r.score >= threshold else None
        if mask is not None and clip is not None:
            mask = mask & clip
        if mask is None or mask.sum() < MIN_PART_PIXELS:
            seg.parts.append(PartMask(name, role, False, 0.0, None))
        else:
            seg.parts.append(PartMask(name, role, True, round(r.score, 4), mask))
    return seg


def box_mask(box: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    H, W = shape
    x0, y0, x1, y1 = np.clip(np.round(box).astype(int), 0, [W, H, W, H])
    m = np.zeros((H, W), bool)
    m[y0:max(y1, y0 + 1), x0:max(x1, x0 + 1)] = True
    return m


class BoxSegmenter:
    """SAM (v1) turning boxes into masks, batched over images (SAM2/SAM3 need torchvision)."""

    def __init__(self, path: str, device: str = "cpu", half: bool | None = None, allow_download: bool = False):
        from transformers import SamModel, SamProcessor
        self.torch, self.dtype = _torch_setup(device, half)
        self.device = device
        self.processor = _load(SamProcessor, path, allow_download)
        self.model = _load(SamModel, path, allow_download).to(device, self.dtype).eval()

    def masks(self, images: list[np.ndarray], boxes: list[np.ndarray]) -> list[tuple[np.ndarray, np.ndarray]]:
        """Per image: (n,H,W) bool masks and (n,) predicted IoU for its (n,4) xyxy boxes."""
        out = [(np.zeros((0, *im.shape[:2]), bool), np.zeros(0)) for im in images]
        todo = [i for i, b in enumerate(boxes) if len(b)]
        if not todo:
            return out
        n = max(len(boxes[i]) for i in todo)  # SAM batches need the same box count per image: repeat the last
        padded = [np.concatenate([boxes[i], np.repeat(boxes[i][-1:], n - len(boxes[i]), 0)]).tolist() for i in todo]
        inputs = self.processor(images=[images[i] for i in todo], input_boxes=padded, return_tensors="pt")
        with self.torch.inference_mode():
            outputs = self.model(pixel_values=inputs["pixel_values"].to(self.device, self.dtype),
                                 input_boxes=inputs["input_boxes"].to(self.device, self.dtype), multimask_output=False)
        masks = self.processor.image_processor.post_process_masks(
            outputs.pred_masks.float().cpu(), inputs["original_sizes"], inputs["reshaped_input_sizes"])
        iou = outputs.iou_scores.float().cpu().numpy()
        for k, i in enumerate(todo):
            m = len(boxes[i])
            out[i] = (masks[k][:m, 0].numpy().astype(bool), iou[k, :m, 0])
        return out


class _BatchedSegmenter:
    """segment() is a batch of one; warm() runs one pass before the service reports SERVING."""

    name = ""

    def segment(self, frame: Frame, object_name: str, desirable: list[str], undesirable: list[str],
                attributes: tuple[str, ...] = (), *, known_type: str = "", target: TargetHint | None = None
                ) -> Segmentation:
        return self.segment_batch([SegmentRequest(frame, object_name, tuple(desirable), tuple(undesirable),
                                                  tuple(attributes), known_type, target)])[0]

    def warm(self) -> None:
        from ovalgrasp.camera import Intrinsics
        frame = Frame(np.full((64, 64, 3), 127, np.uint8), np.ones((64, 64), np.float32),
                      Intrinsics(60.0, 60.0, 32.0, 32.0, 64, 64))
        self.segment_batch([SegmentRequest(frame, "mug", ("handle",), ("body",))])


class _DetectorThenSam(_BatchedSegmenter):
    """Shared flow: best box per phrase from a detector, SAM mask per box."""

    def __init__(self, detector: str, sam: str, device: str = "cpu", threshold: float = 0.1, half: bool | None = None,
                 allow_download: bool = False):
        self.device = device
        self.threshold = threshold
        self.torch, self.dtype = _torch_setup(device, half)
        self._load_detector(detector, allow_download)
        self.sam = BoxSegmenter(sam, device, half, allow_download)

    def segment_batch(self, requests: list[SegmentRequest]) -> list[Segmentation]:
        images = [r.frame.rgb for r in requests]
        phrases = [r.phrases() for r in requests]
        boxes, scores = self._best_boxes(images, phrases)  # per request: (P,4), (P,)
        for r, b, s in zip(requests, boxes, scores):
            if r.target is not None:  # the hint is the object: SAM prompted with its box
                b[0], s[0] = r.hint_box(), 1.0
        masks = self.sam.masks(images, boxes)
        out = []
        for r, (m, _), s in zip(requests, masks, scores):
            out.append(assemble(r, [PhraseResult(m[k], float(s[k])) for k in range(len(s))], self.threshold))
        return out


class Owlv2SamSegmenter(_DetectorThenSam):
    name = "owlv2-sam"

    def _load_detector(self, path, allow_download):
        from transformers import Owlv2ForObjectDetection, Owlv2Processor
        self.processor = _load(Owlv2Processor, path, allow_download)
        self.detector = _load(Owlv2ForObjectDetection, path, allow_download).to(self.device, self.dtype).eval()

    def _best_boxes(self, images, phrases):
        inputs = self.processor(text=phrases, images=images, return_tensors="pt", padding="max_length", truncation=True)
        with self.torch.inference_mode():
            outputs = self.detector(input_ids=inputs["input_ids"].to(self.device),
                                    attention_mask=inputs["attention_mask"].to(self.device),
                                    pixel_values=inputs["pixel_values"].to(self.device, self.dtype))
        probs = self.torch.sigmoid(outputs.logits.float()).cpu().numpy()  # (B, patches, queries)
        pred = outputs.pred_boxes.float().cpu().numpy()  # (B, patches, 4) cxcywh of the padded square
        boxes, scores = [], []
        for b, (im, ph) in enumerate(zip(images, phrases)):
            side = max(im.shape[:2])  # OWLv2 pads to a square at the bottom/right
            best = probs[b, :, :len(ph)].argmax(0)
            cx, cy, w, h = pred[b, best].T * side
            boxes.append(np.stack([cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2], 1))
            scores.append(probs[b, best, np.arange(len(ph))])
        return boxes, scores


class GroundingDinoSamSegmenter(_DetectorThenSam):
    name = "grounding-dino-sam"

    def _load_detector(self, path, allow_download):
        from transformers import GroundingDinoForObjectDetection, GroundingDinoProcessor
        self.processor = _load(GroundingDinoProcessor, path, allow_download)
        self.detector = _load(GroundingDinoForObjectDetection, path, allow_download).to(self.device, self.dtype).eval()

    def _spans(self, phrases: list[str]) -> list[tuple[int, int]]:
        """Token positions of each phrase in "[CLS] p1 . p2 . … [SEP]"."""
        spans, pos = [], 1
        for p in phrases:
            n = len(self.processor.tokenizer(p.lower(), add_special_tokens=False)["input_ids"])
            spans.append((pos, pos + n))
            pos += n + 1
        return spans

    def _best_boxes(self, images, phrases):
        texts = [". ".join(p.lower() for p in ph) + "." for ph in phrases]
        inputs = self.processor(images=images, text=texts, return_tensors="pt", padding=True)
        tensors = {k: v.to(self.device) for k, v in inputs.items()}
        tensors["pixel_values"] = tensors["pixel_values"].to(self.dtype)
        with self.torch.inference_mode():
            outputs = self.detector(**tensors)
        probs = self.torch.sigmoid(outputs.logits.float()).cpu().numpy()  # (B, queries, text positions)
        pred = outputs.pred_boxes.float().cpu().numpy()  # (B, queries, 4) cxcywh, relative to the image
        limit = probs.shape[-1]
        boxes, scores = [], []
        for b, (im, ph) in enumerate(zip(images, phrases)):
            H, W = im.shape[:2]
            per_phrase = np.stack([probs[b, :, s:min(e, limit)].max(1) if s < limit else np.zeros(probs.shape[1])
                                   for s, e in self._spans(ph)], 1)  # (queries, P)
            best = per_phrase.argmax(0)
            cx, cy, w, h = (pred[b, best] * [W, H, W, H]).T
            boxes.append(np.stack([cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2], 1))
            scores.append(per_phrase[best, np.arange(len(ph))])
        return boxes, scores


class ClipSegSegmenter(_BatchedSegmenter):
    """CLIPSeg: one dense relevance map per phrase, all (image, phrase) pairs in one forward pass."""

    name = "clipseg"

    def __init__(self, model: str, device: str = "cpu", threshold: float = 0.3, mask_threshold: float = 0.4,
                 half: bool | None = None, allow_download: bool = False):
        from transformers import CLIPSegForImageSegmentation, CLIPSegProcessor
        self.device, self.threshold, self.mask_threshold = device, threshold, mask_threshold
        self.torch, self.dtype = _torch_setup(device, half)
        self.processor = _load(CLIPSegProcessor, model, allow_download)
        self.model = _load(CLIPSegForImageSegmentation, model, allow_download).to(device, self.dtype).eval()

    def segment_batch(self, requests: list[SegmentRequest]) -> list[Segmentation]:
        pairs = [(r.frame.rgb, p) for r in requests for p in r.phrases()]
        inputs = self.processor(text=[p for _, p in pairs], images=[im for im, _ in pairs], return_tensors="pt",
                                padding=True, truncation=True)
        with self.torch.inference_mode():
            logits = self.model(input_ids=inputs["input_ids"].to(self.device),
                                attention_mask=inputs["attention_mask"].to(self.device),
                                pixel_values=inputs["pixel_values"].to(self.device, self.dtype)).logits
        probs = self.torch.sigmoid(logits.float()).reshape(len(pairs), *logits.shape[-2:]).cpu().numpy()
        out, k = [], 0
        for r in requests:
            H, W = r.frame.rgb.shape[:2]
            results = []
            for _ in r.phrases():
                full = cv2.resize(probs[k], (W, H), interpolation=cv2.INTER_LINEAR)
                mask = full >= self.mask_threshold
                score = float(full[mask].mean()) if mask.any() else float(full.max())
                results.append(PhraseResult(mask if mask.any() else None, score))
                k += 1
            out.append(assemble(r, results, self.threshold))
        return out


