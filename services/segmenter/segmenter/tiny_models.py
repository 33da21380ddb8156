"""Tiny random-weight models built from configs, saved as Hugging Face folders.

They exercise the open-vocabulary backends end to end offline (load path, pre/post-processing,
mask shapes, score ranges, phrase batching) where real weights cannot be downloaded. Their
answers are noise; only the plumbing is real.
"""
from __future__ import annotations

from pathlib import Path

SPECIAL_BOS, SPECIAL_EOS = "<|startoftext|>", "<|endoftext|>"


def _byte_chars() -> list[str]:
    """The 256 printable stand-ins byte-level BPE uses for bytes (GPT-2's table)."""
    keep = [*range(ord("!"), ord("~") + 1), *range(ord("¡"), ord("¬") + 1), *range(ord("®"), ord("ÿ") + 1)]
    extra = iter(range(256, 512))
    return [chr(b) if b in keep else chr(next(extra)) for b in range(256)]


def save_clip_tokenizer(folder: Path, max_length: int = 32) -> int:
    """A character-level CLIP BPE tokenizer; BOS and EOS get the highest ids (OWL pools at argmax(input_ids),
    so an EOS below BOS makes it read the wrong token and find no boxes). Returns the vocabulary size."""
    from transformers import CLIPTokenizer
    chars = _byte_chars()
    vocab = {c: i for i, c in enumerate(chars)}
    vocab.update({c + "</w>": len(chars) + i for i, c in enumerate(chars)})
    vocab[SPECIAL_BOS] = len(vocab)
    vocab[SPECIAL_EOS] = len(vocab)
    folder.mkdir(parents=True, exist_ok=True)
    CLIPTokenizer(vocab=vocab, merges=[], model_max_length=max_length).save_pretrained(folder)
    return len(vocab)


def save_bert_tokenizer(folder: Path) -> int:
    """A BERT word-piece vocabulary laid out like bert-base-uncased where Grounding DINO hard-codes ids
    ([CLS] 101, [SEP] 102, '.' 1012, '?' 1029)."""
    from transformers import BertTokenizer
    fixed = {0: "[PAD]", 100: "[UNK]", 101: "[CLS]", 102: "[SEP]", 103: "[MASK]", 1012: ".", 1029: "?"}
    letters = [chr(c) for c in range(ord("a"), ord("z") + 1)]
    pieces = iter(letters + ["##" + c for c in letters] + [str(d) for d in range(10)])
    tokens = [fixed.get(i) or next(pieces, f"[unused{i}]") for i in range(1040)]
    folder.mkdir(parents=True, exist_ok=True)
    BertTokenizer(vocab={t: i for i, t in enumerate(tokens)}).save_pretrained(folder)
    return len(tokens)


def build_owlv2(folder: Path, image_size: int = 64) -> Path:
    import torch
    from transformers import Owlv2Config, Owlv2ForObjectDetection, Owlv2ImageProcessorPil, Owlv2Processor
    vocab = save_clip_tokenizer(folder)
    torch.manual_seed(0)
    text = {"vocab_size": vocab, "hidden_size": 32, "intermediate_size": 37, "num_hidden_layers": 2,
            "num_attention_heads": 4, "max_position_embeddings": 32, "bos_token_id": vocab - 2,
            "eos_token_id": vocab - 1, "pad_token_id": vocab - 1}
    vision = {"hidden_size": 32, "intermediate_size": 37, "num_hidden_layers": 2, "num_attention_heads": 4,
              "image_size": image_size, "patch_size": 16}
    model = Owlv2ForObjectDetection(Owlv2Config(text_config=text, vision_config=vision, projection_dim=32)).eval()
    model.save_pretrained(folder)
    from transformers import CLIPTokenizer
    processor = Owlv2Processor(Owlv2ImageProcessorPil(size={"height": image_size, "width": image_size}),
                               CLIPTokenizer.from_pretrained(folder))
    processor.save_pretrained(folder)
    return folder


def build_grounding_dino(folder: Path, image_size: int = 256) -> Path:
    import torch
    from transformers import (BertTokenizer, GroundingDinoConfig, GroundingDinoForObjectDetection,
                              GroundingDinoImageProcessorPil, GroundingDinoProcessor)
    vocab = save_bert_tokenizer(folder)
    torch.manual_seed(0)
    config = GroundingDinoConfig(
        backbone_config={"model_type": "swin", "embed_dim": 16, "depths": [1, 1, 1, 1], "num_heads": [1, 1, 2, 2],
                         "window_size": 4, "image_size": image_size, "out_features": ["stage2", "stage3", "stage4"],
                         "out_indices": [2, 3, 4]},
        text_config={"model_type": "bert", "vocab_size": vocab, "hidden_size": 32, "num_hidden_layers": 1,
                     "num_attention_heads": 2, "intermediate_size": 37, "max_position_embeddings": 64},
        d_model=32, encoder_layers=1, decoder_layers=2, encoder_ffn_dim=32, decoder_ffn_dim=32,
        encoder_attention_heads=2, decoder_attention_heads=2, num_queries=20, num_feature_levels=3,
        encoder_n_points=2, decoder_n_points=2, max_text_len=64, use_timm_backbone=False)
    GroundingDinoForObjectDetection(config).eval().save_pretrained(folder)
    processor = GroundingDinoProcessor(
        GroundingDinoImageProcessorPil(size={"shortest_edge": image_size, "longest_edge": image_size}),
        BertTokenizer.from_pretrained(folder))
    processor.save_pretrained(folder)
    return folder


def build_sam(folder: Path, image_size: int = 64) -> Path:
    import torch
    from transformers import SamConfig, SamImageProcessorPil, SamModel, SamProcessor
    torch.manual_seed(0)
    hidden = 32  # the prompt encoder's hidden size must equal 2 * num_pos_feats
    config = SamConfig(
        vision_config={"hidden_size": 32, "output_channels": hidden, "num_hidden_layers": 2, "num_attention_heads": 2,
                       "image_size": image_size, "patch_size": 16, "mlp_dim": 64, "global_attn_indexes": [1],
                       "num_pos_feats": hidden // 2, "window_size": 2},
        prompt_encoder_config={"hidden_size": hidden, "image_size": image_size, "patch_size": 16},
        mask_decoder_config={"hidden_size": hidden, "num_hidden_layers": 2, "num_attention_heads": 2,
                             "mlp_dim": 64, "iou_head_hidden_dim": 32})
    SamModel(config).eval().save_pretrained(folder)
    SamProcessor(SamImageProcessorPil(size={"longest_edge": image_size},
                                      pad_size={"height": image_size, "width": image_size})).save_pretrained(folder)
    return folder


def build_clipseg(folder: Path, image_size: int = 64) -> Path:
    import torch
    from transformers import (CLIPSegConfig, CLIPSegForImageSegmentation, CLIPSegProcessor, CLIPTokenizer,
                              ViTImageProcessorPil)
    vocab = save_clip_tokenizer(folder)
    torch.manual_seed(0)
    config = CLIPSegConfig(
        text_config={"vocab_size": vocab, "hidden_size": 32, "intermediate_size": 37, "num_hidden_layers": 3,
                     "num_attention_heads": 4, "max_position_embeddings": 32, "bos_token_id": vocab - 2,
                     "eos_token_id": vocab - 1, "pad_token_id": vocab - 1},
        vision_config={"hidden_size": 32, "intermediate_size": 37, "num_hidden_layers": 3, "num_attention_heads": 4,
                       "image_size": image_size, "patch_size": 16},
        projection_dim=32, reduce_dim=16, extract_layers=[0, 1, 2], decoder_num_attention_heads=2)
    CLIPSegForImageSegmentation(config).eval().save_pretrained(folder)
    CLIPSegProcessor(ViTImageProcessorPil(size={"height": image_size, "width": image_size}),
                     CLIPTokenizer.from_pretrained(folder)).save_pretrained(folder)
    return folder


BUILDERS = {"owlv2": build_owlv2, "grounding-dino": build_grounding_dino, "sam": build_sam, "clipseg": build_clipseg}


def build_all(root: Path) -> dict[str, Path]:
    return {name: build(Path(root) / name) for name, build in BUILDERS.items()}
