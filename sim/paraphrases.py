"""Paraphrased tasks the knowledge base has not seen verbatim, with ground truth (object, desirable).

Used to measure how the decomposer generalises beyond the suite's own phrasings
(bench/bench_decomposer.py). Undesirable parts are checked only for not overlapping the desirable set.
"""
from .tasks import Task, _t

PARAPHRASES: list[Task] = [
    _t("mug", "I'd like a sip of my coffee", ["handle"], ["body"]),
    _t("mug", "grab my cup of tea so I can drink", ["handle"], ["body"]),
    _t("mug", "put the cup on the rack hook", ["body"], ["handle"]),
    _t("mug", "pass me that mug", ["body"], ["handle"]),
    _t("teapot", "serve some tea from the teapot", ["handle"], ["spout"]),
    _t("kettle", "remove the kettle's lid", ["lid"], ["spout"]),
    _t("kettle", "carry the kettle over to the counter", ["handle"], ["spout"]),
    _t("pitcher", "fill my glass from the jug", ["handle"], ["spout"]),
    _t("pitcher", "give the jug to her", ["body"], ["handle"]),
    _t("knife", "slice the tomatoes", ["handle"], ["blade"]),
    _t("knife", "chop the onion with a kitchen knife", ["handle"], ["blade"]),
    _t("knife", "give me the knife, handle towards me", ["blade"], ["handle"]),
    _t("hammer", "pound this nail into the board", ["handle"], ["head"]),
    _t("hammer", "pass the hammer to the carpenter", ["head"], ["handle"]),
    _t("frying pan", "cook an omelette in the skillet", ["handle"], ["pan"]),
    _t("frying pan", "toss the vegetables in the pan", ["handle"], ["pan"]),
    _t("spatula", "turn the pancakes over with the spatula", ["handle"], ["head"]),
    _t("spatula", "give the spatula to the cook", ["head"], ["handle"]),
    _t("screwdriver", "loosen that screw", ["handle"], ["shaft"]),
    _t("screwdriver", "pass the screwdriver over", ["shaft"], ["handle"]),
    _t("scissors", "snip this ribbon", ["finger loops"], ["blades"]),
    _t("scissors", "trim the paper with the shears", ["finger loops"], ["blades"]),
    _t("bottle", "unscrew the cap of the water bottle", ["cap"], []),
    _t("bottle", "pour me some water from the bottle", ["body"], ["cap"]),
    _t("soda can", "crack open a coke can", ["body"], ["pull tab"]),
    _t("soup can", "scan the soup tin at the checkout", ["body"], ["barcode"]),
    _t("soup can", "let me read the ingredients on the can of soup", ["body"], ["label"]),
    _t("toothbrush", "clean my teeth", ["handle"], ["head"]),
    _t("wine glass", "sip wine from the goblet", ["stem"], ["bowl"]),
    _t("wine glass", "make a toast with the champagne glass", ["stem"], ["bowl"]),
    _t("saucepan", "move the saucepan onto the burner", ["handle"], []),
    _t("cooking pot", "lift the pot off the stove", ["side handles"], ["lid"]),
    _t("ladle", "scoop some stew with the ladle", ["handle"], ["bowl"]),
    _t("flashlight", "point the torch at the wall", ["barrel"], ["head"]),
    _t("flashlight", "replace the batteries in the torch", ["head"], []),
    _t("spray bottle", "mist the plants", ["body"], ["nozzle"]),
    _t("spray bottle", "pull the trigger on the sprayer", ["trigger"], ["nozzle"]),
    _t("power drill", "bore a hole with the cordless drill", ["grip"], ["chuck"]),
    _t("power drill", "swap the bit in the drill", ["body"], ["chuck"]),
    _t("teddy bear", "cuddle the teddy", ["body"], ["head"]),
    _t("cereal box", "put the carton of cereal in the cupboard", ["box"], []),
    _t("cereal box", "ring up the cereal box at the register by its barcode", ["box"], ["barcode"]),
    _t("spoon", "taste the soup with a spoon", ["handle"], ["bowl"]),
    _t("wrench", "turn the nut using the spanner", ["handle"], ["head"]),
    _t("paintbrush", "brush paint onto the fence", ["handle"], ["bristles"]),
]


def _by_intent(obj: str, text: str, intent: str) -> Task:
    from ovalgrasp.knowledge import load_knowledge_base
    i = load_knowledge_base().resolve(obj, intent)
    return _t(obj, text, i.desirable, i.undesirable)


# Written before the embedding matcher existed, and not used to tune it: object words outside the
# knowledge base's synonyms ("cleaver", "wok", "lantern"), verbs outside its keywords ("sear",
# "julienne"), and requests with no graspable object (object None: the answer must be "unknown").
HELD_OUT: list[Task] = [
    _by_intent("mug", "I want to enjoy my cappuccino", "use"),
    _by_intent("mug", "hook the coffee cup onto the peg", "hang"),
    _by_intent("kettle", "decant the hot water from the teakettle", "use"),
    _by_intent("kettle", "put the whistling kettle on the hob", "move"),
    _by_intent("pitcher", "top up my glass with lemonade from the pitcher", "use"),
    _by_intent("pitcher", "pour lemonade from the ewer", "use"),
    _by_intent("knife", "julienne the carrots", "use"),
    _by_intent("knife", "cut the bread with the cleaver", "use"),
    _by_intent("knife", "carve the roast chicken", "use"),
    _by_intent("hammer", "drive the tack into the wall with the sledgehammer", "use"),
    _by_intent("hammer", "knock the nail in", "use"),
    _by_intent("frying pan", "sear the steak", "use"),
    _by_intent("frying pan", "scramble eggs in the wok", "use"),
    _by_intent("frying pan", "hand the wok to the chef", "handover"),
    _by_intent("spatula", "use the fish slice to lift the fillet", "use"),
    _by_intent("scissors", "clip the coupon out of the magazine", "use"),
    _by_intent("scissors", "give the clippers to your colleague", "handover"),
    _by_intent("bottle", "take a swig from the flask", "use"),
    _by_intent("bottle", "pass the thermos to the hiker", "handover"),
    _by_intent("soup can", "put the tin of beans in the pantry", "use"),
    _by_intent("toothbrush", "scrub my molars", "use"),
    _by_intent("wine glass", "swirl the merlot in the stemware", "use"),
    _by_intent("cooking pot", "carry the dutch oven to the table", "use"),
    _by_intent("ladle", "dish out the chowder with the soup ladle", "use"),
    _by_intent("flashlight", "light up the crawl space with the lantern", "use"),
    _by_intent("flashlight", "give the torch to the kid", "handover"),
    _by_intent("spray bottle", "spritz the window cleaner on the glass pane", "use"),
    _by_intent("power drill", "make holes in the brick with the hammer drill", "use"),
    _by_intent("teddy bear", "snuggle the plush toy", "use"),
    _by_intent("cereal box", "stack the corn flakes packet on the shelf", "use"),
    _by_intent("spoon", "stir my latte", "use"),
    _by_intent("spoon", "feed the baby some porridge", "use"),
    _by_intent("wrench", "loosen the bolt with the monkey wrench", "use"),
    _by_intent("paintbrush", "varnish the table", "use"),
    _by_intent("screwdriver", "tighten the screw in the hinge by hand", "use"),
    Task("tell me a joke", None, ()),
    Task("what is the weather like today", None, ()),
    Task("open the front door", None, ()),
    Task("turn on the lights in the hall", None, ()),
    Task("sing me a song", None, ()),
]

# Phrasings for tuning the embedding matcher's thresholds (HELD_OUT is kept for measuring it).
DEV: list[Task] = [
    _by_intent("knife", "dice the onions", "use"),
    _by_intent("mug", "drink hot cocoa from the beaker", "use"),
    _by_intent("bottle", "sip from the canteen", "use"),
    _by_intent("teddy bear", "hug the stuffed rabbit", "use"),
    _by_intent("flashlight", "shine the headlamp into the cave", "use"),
    _by_intent("spoon", "eat my yoghurt", "use"),
    _by_intent("paintbrush", "apply primer to the door", "use"),
    _by_intent("wine glass", "fill the chalice with wine", "use"),
    _by_intent("kettle", "boil some water", "use"),
    _by_intent("spatula", "flip the crepe over", "use"),
    _by_intent("power drill", "drive the screws with the impact driver", "use"),
    _by_intent("ladle", "serve the broth", "use"),
    _by_intent("hammer", "smash the walnut with the gavel", "use"),
    _by_intent("frying pan", "fry an egg in the griddle pan", "use"),
    Task("book a flight to paris", None, ()),
    Task("close the window", None, ()),
]
