"""Tasks with ground truth for the unseen family (sim/objects_unseen.py), written before any tuning on it.

Same `Task` dataclass and the same definition as sim/tasks.py: desirable = the parts to grasp because that
serves the task; undesirable = parts that must stay free, are unsafe to hold, or would block the task.
The intents follow issue #11: use a tool → its handle, away from the working end; hand over → grasp the
working end and offer the handle; open → the cap or lid; pour → the handle (or body), away from the
spout or opening; read or scan a label → hold the body, keep the label free.

Phrasings are deliberately unlike sim/tasks.py and name no colour, size or place, so the look-alike
trials can reuse them (nothing in them tells two instances of a type apart).
"""
from __future__ import annotations

from .tasks import Task


def _t(obj, text, desirable, undesirable=()):
    return Task(text, obj, tuple(desirable), tuple(undesirable))


UNSEEN_TASKS: dict[str, list[Task]] = {
    "teapot": [_t("teapot", "pour everyone a cup of tea from the teapot", ["handle"], ["spout", "lid"]),
               _t("teapot", "lift the lid of the teapot to add more leaves", ["knob"], ["spout"]),
               _t("teapot", "pass the teapot across so they can hold its handle", ["body"], ["handle"])],
    "saucepan": [_t("saucepan", "warm the milk up in the saucepan", ["handle"], ["body"]),
                 _t("saucepan", "tip the boiled water out of the saucepan", ["handle"], ["body"]),
                 _t("saucepan", "give the saucepan to the chef handle first", ["body"], ["handle"])],
    "watering can": [_t("watering can", "water the herbs with the watering can", ["handle"], ["spout"]),
                     _t("watering can", "carry the watering can over to the flower bed", ["handle"], ["spout"]),
                     _t("watering can", "hand me the watering can so I can take the handle", ["body"], ["handle"])],
    "whisk": [_t("whisk", "whisk the eggs for an omelette", ["handle"], ["wires"]),
              _t("whisk", "beat the cream until it is stiff using the whisk", ["handle"], ["wires"]),
              _t("whisk", "pass the whisk to the baker", ["wires"], ["handle"])],
    "umbrella": [_t("umbrella", "take the umbrella along, it is about to rain", ["handle"], ["canopy"]),
                 _t("umbrella", "shake the water off the umbrella", ["handle"], ["canopy"]),
                 _t("umbrella", "offer the umbrella to our guest so they can grab the handle", ["canopy"], ["handle"])],
    "spray can": [_t("spray can", "spray the bike frame with the spray can", ["body"], ["nozzle"]),
                  _t("spray can", "read the warnings printed on the spray can", ["body"], ["label"]),
                  _t("spray can", "give the spray can a good shake", ["body"], ["nozzle"])],
    "thermos": [_t("thermos", "unscrew the cap from the thermos", ["cap"], []),
                _t("thermos", "pour hot coffee out of the thermos", ["body"], ["cap"]),
                _t("thermos", "put the thermos in my backpack", ["body"], [])],
    "cleaver": [_t("cleaver", "chop the pork ribs with the cleaver", ["handle"], ["blade"]),
                _t("cleaver", "pass the cleaver to the butcher with the handle towards him", ["blade"], ["handle"]),
                _t("cleaver", "crush the garlic with the flat of the cleaver", ["handle"], ["blade"])],
    "mallet": [_t("mallet", "knock the tent pegs in with the mallet", ["handle"], ["head"]),
               _t("mallet", "hand the mallet over to the carpenter", ["head"], ["handle"])],
    "ice-cream scoop": [_t("ice-cream scoop", "use the ice-cream scoop to fill the cone", ["handle"], ["bowl"]),
                        _t("ice-cream scoop", "hand the ice-cream scoop to the kid", ["bowl"], ["handle"])],
    "tongs": [_t("tongs", "turn the sausages on the grill with the tongs", ["handle"], ["tips"]),
              _t("tongs", "serve the salad using the tongs", ["handle"], ["tips"]),
              _t("tongs", "pass the tongs to whoever is grilling", ["tips"], ["handle"])],
    "colander": [_t("colander", "drain the spaghetti in the colander", ["handles"], ["bowl"]),
                 _t("colander", "rinse the berries in the colander under the tap", ["handles"], ["bowl"])],
    "rolling pin": [_t("rolling pin", "roll out the pastry with the rolling pin", ["handles"], ["roller"]),
                    _t("rolling pin", "hand the rolling pin to the baker", ["roller"], ["handles"])],
    "measuring cup": [_t("measuring cup", "measure out some flour with the measuring cup", ["handle"], ["body"]),
                      _t("measuring cup", "pour the milk from the measuring cup into the bowl", ["handle"], ["spout"]),
                      _t("measuring cup", "hand over the measuring cup", ["body"], ["handle"])],
    "fork": [_t("fork", "eat the pasta with the fork", ["handle"], ["tines"]),
             _t("fork", "give the fork to the guest so they can take it by the handle", ["tines"], ["handle"])],
    "pliers": [_t("pliers", "bend the wire with the pliers", ["handles"], ["jaws"]),
               _t("pliers", "hand the pliers to the electrician", ["jaws"], ["handles"]),
               _t("pliers", "grip the nail with the pliers and pull it out", ["handles"], ["jaws"])],
    "saw": [_t("saw", "cut the plank in half with the saw", ["handle"], ["blade"]),
            _t("saw", "hand the saw to the carpenter", ["blade"], ["handle"])],
    "hairbrush": [_t("hairbrush", "brush out the tangles with the hairbrush", ["handle"], ["bristles"]),
                  _t("hairbrush", "pull the loose hair out of the hairbrush", ["handle"], ["bristles"]),
                  _t("hairbrush", "pass her the hairbrush", ["head"], ["handle"])],
    "ketchup bottle": [_t("ketchup bottle", "squeeze the ketchup bottle over the fries", ["body"], ["cap"]),
                       _t("ketchup bottle", "flip open the cap of the ketchup bottle", ["cap"], []),
                       _t("ketchup bottle", "read the ingredients on the ketchup bottle", ["body"], ["label"])],
    "jar": [_t("jar", "twist the lid off the jar", ["lid"], []),
            _t("jar", "check the best-before date on the jar's label", ["body"], ["label"]),
            _t("jar", "put the jar back in the fridge", ["body"], [])],
    "milk carton": [_t("milk carton", "pour some milk from the milk carton", ["body"], ["cap"]),
                    _t("milk carton", "open the milk carton", ["cap"], []),
                    _t("milk carton", "scan the milk carton's barcode at the till", ["body"], ["barcode"])],
    "tennis racket": [_t("tennis racket", "hit a forehand with the tennis racket", ["handle"], ["head", "strings"]),
                      _t("tennis racket", "pass the tennis racket to the player", ["head"], ["handle"])],
    "trowel": [_t("trowel", "dig a hole for the bulbs with the trowel", ["handle"], ["blade"]),
               _t("trowel", "hand the trowel to the gardener", ["blade"], ["handle"])],
    "plunger": [_t("plunger", "unclog the sink with the plunger", ["handle"], ["cup"]),
                _t("plunger", "hand the plunger to the plumber", ["cup"], ["handle"])],
    "pizza cutter": [_t("pizza cutter", "slice the pizza with the pizza cutter", ["handle"], ["wheel"]),
                     _t("pizza cutter", "hand the pizza cutter to the cook", ["wheel"], ["handle"])],
}

# Types and tasks whose named parts a camera looking straight down sees (for the top-down trials).
TOPDOWN_TASKS: list[tuple[str, int]] = [
    ("whisk", 0), ("cleaver", 0), ("saucepan", 0), ("pliers", 1), ("saw", 0), ("tongs", 0), ("hairbrush", 0),
    ("teapot", 1), ("tennis racket", 1), ("trowel", 0), ("rolling pin", 0), ("fork", 0), ("pizza cutter", 0),
    ("mallet", 0), ("watering can", 1), ("measuring cup", 0),
]

# Other names that mean the same object, accepted when scoring the decomposed object (ground truth's own
# list, independent of the knowledge base). Spelling variants that differ only in spaces, hyphens or case
# ("ice cream scoop", "tea pot", "hair brush") are accepted anyway.
OBJECT_ALIASES: dict[str, tuple[str, ...]] = {
    "teapot": (), "saucepan": ("sauce pan", "milk pan"), "watering can": ("watering pot",),
    "whisk": ("balloon whisk", "egg whisk", "egg beater"), "umbrella": ("brolly",),
    "spray can": ("aerosol can", "aerosol", "spray paint can"),
    "thermos": ("vacuum flask", "thermos flask", "flask", "insulated bottle"),
    "cleaver": ("meat cleaver", "butcher's cleaver"), "mallet": ("rubber mallet", "wooden mallet"),
    "ice-cream scoop": ("ice cream scooper", "scoop"), "tongs": ("kitchen tongs", "grill tongs", "serving tongs"),
    "colander": ("strainer", "pasta strainer"), "rolling pin": (), "measuring cup": ("measuring jug",),
    "fork": ("dinner fork", "table fork"), "pliers": ("pair of pliers",), "saw": ("handsaw", "hand saw"),
    "hairbrush": ("paddle brush",), "ketchup bottle": ("squeeze bottle", "ketchup"),
    "jar": ("jam jar", "glass jar", "mason jar"), "milk carton": ("carton of milk", "carton"),
    "tennis racket": ("tennis racquet", "racket", "racquet"), "trowel": ("garden trowel", "hand trowel"),
    "plunger": ("sink plunger", "toilet plunger"), "pizza cutter": ("pizza wheel",),
}
