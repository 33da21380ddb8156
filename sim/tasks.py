"""Natural-language tasks with ground truth {object, desirable parts, undesirable parts}.

Desirable = the parts to grasp because that facilitates the task; undesirable = parts that must stay
free, are unsafe to hold, or would block the task (the paper's definition).
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Task:
    text: str
    object: str
    desirable: tuple[str, ...]
    undesirable: tuple[str, ...] = ()

    def as_dict(self) -> dict:
        return {"task": self.text, "object": self.object, "desirable": list(self.desirable),
                "undesirable": list(self.undesirable)}


def _t(obj, text, desirable, undesirable=()):
    return Task(text, obj, tuple(desirable), tuple(undesirable))


TASKS: dict[str, list[Task]] = {
    "mug": [_t("mug", "drink coffee from the mug", ["handle"], ["body"]),
            _t("mug", "hang the mug on a hook by its handle", ["body"], ["handle"]),
            _t("mug", "hand me the mug so I can take it by the handle", ["body"], ["handle"])],
    "kettle": [_t("kettle", "pour the tea from the kettle", ["handle"], ["spout", "lid"]),
               _t("kettle", "open the lid of the kettle", ["lid"], ["spout"]),
               _t("kettle", "move the kettle to the stove", ["handle"], ["spout"])],
    "pitcher": [_t("pitcher", "pour water from the pitcher", ["handle"], ["spout"]),
                _t("pitcher", "take the lid off the pitcher", ["lid"], ["spout"]),
                _t("pitcher", "hand the pitcher to someone by its handle", ["body"], ["handle"])],
    "knife": [_t("knife", "cut the bread with the knife", ["handle"], ["blade"]),
              _t("knife", "hand the knife to someone safely", ["blade"], ["handle"]),
              _t("knife", "spread butter with the knife", ["handle"], ["blade"])],
    "hammer": [_t("hammer", "hammer a nail", ["handle"], ["head"]),
               _t("hammer", "hand the hammer to a coworker", ["head"], ["handle"]),
               _t("hammer", "pull out a nail with the hammer", ["handle"], ["head"])],
    "frying pan": [_t("frying pan", "fry an egg in the frying pan", ["handle"], ["pan"]),
                   _t("frying pan", "flip the pancake in the frying pan", ["handle"], ["pan"]),
                   _t("frying pan", "hand the frying pan to the cook", ["pan"], ["handle"])],
    "spatula": [_t("spatula", "flip the burger with the spatula", ["handle"], ["head"]),
                _t("spatula", "pass the spatula to the chef", ["head"], ["handle"]),
                _t("spatula", "scrape the griddle with the spatula", ["handle"], ["head"])],
    "screwdriver": [_t("screwdriver", "tighten the screw with the screwdriver", ["handle"], ["shaft"]),
                    _t("screwdriver", "hand over the screwdriver handle first", ["shaft"], ["handle"]),
                    _t("screwdriver", "pry open the paint can with the screwdriver", ["handle"], ["shaft"])],
    "scissors": [_t("scissors", "cut the paper with the scissors", ["finger loops"], ["blades"]),
                 _t("scissors", "hand the scissors to a child safely", ["blades"], ["finger loops"]),
                 _t("scissors", "open the package with the scissors", ["finger loops"], ["blades"])],
    "bottle": [_t("bottle", "open the bottle", ["cap"], []),
               _t("bottle", "pour a drink from the bottle", ["body"], ["cap"]),
               _t("bottle", "show me the label on the bottle", ["body"], ["label"])],
    "soda can": [_t("soda can", "open the soda can", ["body"], ["pull tab"]),
                 _t("soda can", "drink from the soda can", ["body"], ["pull tab"]),
                 _t("soda can", "pull the tab off the soda can", ["pull tab"], [])],
    "soup can": [_t("soup can", "scan the barcode on the soup can", ["body"], ["barcode"]),
                 _t("soup can", "read the label on the soup can", ["body"], ["label"]),
                 _t("soup can", "put the soup can in the pantry", ["label"], [])],
    "toothbrush": [_t("toothbrush", "brush my teeth", ["handle"], ["head"]),
                   _t("toothbrush", "put toothpaste on the toothbrush", ["handle"], ["head"]),
                   _t("toothbrush", "hand the toothbrush over handle first", ["head"], ["handle"])],
    "wine glass": [_t("wine glass", "drink wine from the glass", ["stem"], ["bowl"]),
                   _t("wine glass", "pour wine into the wine glass", ["stem"], ["bowl"]),
                   _t("wine glass", "clean the base of the wine glass", ["bowl"], ["base"])],
    "cooking pot": [_t("cooking pot", "carry the cooking pot to the stove", ["side handles"], ["lid"]),
                    _t("cooking pot", "check the soup inside the cooking pot", ["lid knob"], ["body"]),
                    _t("cooking pot", "pour out the soup from the cooking pot", ["side handles"], ["lid"])],
    "ladle": [_t("ladle", "serve soup with the ladle", ["handle"], ["bowl"]),
              _t("ladle", "stir the stew with the ladle", ["handle"], ["bowl"]),
              _t("ladle", "hand the ladle to the cook", ["bowl"], ["handle"])],
    "flashlight": [_t("flashlight", "shine the flashlight into the dark room", ["barrel"], ["head"]),
                   _t("flashlight", "change the batteries of the flashlight", ["head"], []),
                   _t("flashlight", "hand the flashlight to someone", ["head"], ["barrel"])],
    "spray bottle": [_t("spray bottle", "spray the plants with the spray bottle", ["body"], ["nozzle"]),
                     _t("spray bottle", "squeeze the trigger of the spray bottle", ["trigger"], ["nozzle"]),
                     _t("spray bottle", "refill the spray bottle", ["body"], ["trigger"])],
    "power drill": [_t("power drill", "drill a hole in the wall", ["grip"], ["chuck"]),
                    _t("power drill", "change the drill bit of the power drill", ["body"], ["chuck"]),
                    _t("power drill", "hand the power drill to a worker", ["body"], ["grip"])],
    "teddy bear": [_t("teddy bear", "hug the teddy bear", ["body"], ["head"]),
                   _t("teddy bear", "wave the teddy bear's arm", ["arms"], []),
                   _t("teddy bear", "pick up the teddy bear by its head", ["head"], [])],
    "cereal box": [_t("cereal box", "scan the barcode on the cereal box", ["box"], ["barcode"]),
                   _t("cereal box", "pour cereal from the cereal box", ["box"], ["barcode"]),
                   _t("cereal box", "put the cereal box on the shelf", ["box"], [])],
    "spoon": [_t("spoon", "eat soup with the spoon", ["handle"], ["bowl"]),
              _t("spoon", "stir the coffee with the spoon", ["handle"], ["bowl"]),
              _t("spoon", "hand the spoon to someone", ["bowl"], ["handle"])],
    "wrench": [_t("wrench", "tighten the bolt with the wrench", ["handle"], ["head"]),
               _t("wrench", "hand the wrench to the mechanic", ["head"], ["handle"]),
               _t("wrench", "loosen the nut with the wrench", ["handle"], ["head"])],
    "paintbrush": [_t("paintbrush", "paint the wall with the paintbrush", ["handle"], ["bristles"]),
                   _t("paintbrush", "dip the paintbrush in paint", ["handle"], ["bristles"]),
                   _t("paintbrush", "hand the paintbrush to the painter", ["bristles"], ["handle"])],
}

# The paper's protocol: 20 objects × 3 tasks.
SINGLE_OBJECT_TYPES = ["mug", "kettle", "knife", "hammer", "frying pan", "spatula", "screwdriver", "scissors",
                       "bottle", "soda can", "soup can", "toothbrush", "wine glass", "cooking pot", "ladle",
                       "flashlight", "spray bottle", "power drill", "teddy bear", "cereal box"]

VISUAL_TASKS = [
    _t("soup can", "scan the barcode on the soup can", ["body"], ["barcode"]),
    _t("soup can", "grab the soup can without covering its barcode", ["body"], ["barcode"]),
    _t("soup can", "read the label on the soup can", ["body"], ["label"]),
    _t("cereal box", "scan the barcode on the cereal box", ["box"], ["barcode"]),
    _t("cereal box", "pick up the cereal box so the barcode stays visible", ["box"], ["barcode"]),
    _t("bottle", "show me the label on the bottle", ["body"], ["label"]),
    _t("bottle", "hold the bottle without hiding the label", ["body"], ["label"]),
]
