# OVAL-Grasp knowledge base: part kinds, intents shared by every object, and the core object types (with
# geometric priors tuned on the simulated suite). More object types: knowledge_objects.yaml (same object schema).
# Loaded and validated by ovalgrasp.knowledge: an unknown key, a part of no known kind, a duplicate object synonym
# or an intent naming a part the object lacks fails at load.
#
# part_kinds: functional roles a part can have, for any object. synonyms: words that name a part of that kind on
#   any object (canonicalised to the object's one part of that kind); rules: the segmenter's default rule by the
#   object's shape, used when a part gives none.
# intents: what a task asks for, by part kind. keywords: words of tasks with that intent; desirable: kinds in order
#   of preference, the first the object has is grasped; undesirable: every part of these kinds stays free.
#   "use" is the default intent. An object's own `tasks` refine these (same name: theirs wins).
#
# objects:
#   synonyms: names of the object, the first its key; description: one sentence (embedded to find the nearest known
#   type for an object word the knowledge base does not hold)
#   footprint_m, height_m: the usual range of the object's extent on the table (xy diagonal) and its height
#        above it, resting as usual (segmenter prior for picking the object among several)
#   shape: upright (stands on its base; parts by height and side protrusions) | elongated (lies
#        flat; parts along its long axis) | box
#   parts: name -> {kind, synonyms (optional), rule (optional: the kind's default for the shape)}
#   part rules (segmenter priors, in the object's gravity-aligned frame):
#   core                       what no other rule claims (the main body)
#   top: f                     the top f of the height          bottom: f   the bottom f
#                              (a part of kind cap or nozzle: only the narrow top within it, when one is seen;
#                              of kind knob on an upright object: down to where the lid under it widens, up to 2f)
#   bump: f                    within the top f, the highest round bump standing out of the surface round it (a
#                              cap on a carton's sloping top: a box's edges and ridge stand out too, but are long);
#                              optional top: g, the top g where none is seen
#   arch: f                    within the top f, what is thin beside the body's bulk or rises above its top
#                              (round the axis only the crown: a filler neck is the body's), and the grip below
#                              joined to it (a handle arching over the top and down a side: a watering can's)
#   narrow_end: f              the top f, or the bottom f where the bottom is clearly the narrower end (a cap)
#   band: [lo, hi]             a height band, fractions of the height
#   protrusion: sel            points outside the core's radius; sel = largest | smallest | highest | lowest |
#                              farthest | looped (returns to the body at its top) | all; optional tip: f keeps the outer f of it,
#                              split: upper | lower keeps the half above / below its median height
#   end: [by, f]               one end of the long axis, f of the length (cut where the profile steps, at most 3f); by = taller | shorter | wider | narrower (cross-section) | bigger (width × height: arms spread apart either way)
#                              far | near (from the bulk; far: past the neck that joins it); it moves to a colour change
#                              near f unless cut: width (a fork's steel neck is its handle's: its tines start where
#                              it widens)
#   section: thick | thin      along the long axis, the thickest stretch (a rolling pin's roller) or the rest
#   inside: [part, f]          of a part listed before it, the points farther inside its outline on the table than f
#                              of its deepest point's depth (a racket's string bed inside its frame)
#   texture: barcode | label   visual parts found in the RGB image inside the object
#   Rules claim points in the order the parts are listed; core takes what is left.
#   tasks: the object's own intents matched by keywords (they override the shared intents of the same name).
version: 2
part_kinds:
  handle: {synonyms: [handle, grip, hilt, handgrip], rules: {upright: {protrusion: largest}, elongated: core, box: {top: 0.25}}}
  body: {synonyms: [body, side, sides, housing, main body], rules: {upright: core, elongated: core, box: core}}
  blade: {synonyms: [blade, blades, edge, cutting edge], rules: {upright: {top: 0.5}, elongated: {end: [wider, 0.55]}, box: {top: 0.3}}}
  tip: {synonyms: [tip, point, tines, prongs, nib, bit], rules: {upright: {top: 0.15}, elongated: {end: [narrower, 0.25]}, box: {top: 0.15}}}
  head: {synonyms: [head, working end, jaws], rules: {upright: {top: 0.3}, elongated: {end: [wider, 0.35]}, box: {top: 0.3}}}
  bristles: {synonyms: [bristles, brush, hairs], rules: {upright: {top: 0.3}, elongated: {end: [wider, 0.3]}, box: {top: 0.3}}}
  strings: {synonyms: [strings, string bed, mesh, netting], rules: {upright: {top: 0.3}, elongated: {end: [wider, 0.3]}, box: {top: 0.3}}}
  bowl: {synonyms: [bowl, scoop], rules: {upright: core, elongated: {end: [wider, 0.3]}, box: core}}
  spout: {synonyms: [spout, lip, snout], rules: {upright: {protrusion: largest}, elongated: {end: [narrower, 0.2]}, box: {top: 0.1}}}
  nozzle: {synonyms: [nozzle, outlet, sprayer], rules: {upright: {top: 0.12}, elongated: {end: [narrower, 0.2]}, box: {top: 0.1}}}
  lid: {synonyms: [lid, cover], rules: {upright: {top: 0.12}, elongated: {end: [wider, 0.2]}, box: {top: 0.1}}}
  cap: {synonyms: [cap, stopper, cork, screw cap], rules: {upright: {narrow_end: 0.1}, elongated: {end: [wider, 0.2]}, box: {top: 0.1}}}
  knob: {synonyms: [knob, dial], rules: {upright: {top: 0.1, inner: 0.3}, elongated: {end: [taller, 0.15]}, box: {top: 0.1}}}
  tab: {synonyms: [tab, pull tab, ring pull], rules: {upright: {top: 0.04}, elongated: {end: [narrower, 0.1]}, box: {top: 0.05}}}
  trigger: {synonyms: [trigger, button, switch, lever], rules: {upright: {protrusion: smallest}, elongated: {end: [taller, 0.2]}, box: {top: 0.15}}}
  rim: {synonyms: [rim, mouth, opening], rules: {upright: {top: 0.08}, elongated: {end: [wider, 0.15]}, box: {top: 0.08}}}
  base: {synonyms: [base, foot, stand, bottom], rules: {upright: {bottom: 0.1}, elongated: {end: [wider, 0.2]}, box: {bottom: 0.1}}}
  shaft: {synonyms: [shaft, neck, rod], rules: {upright: {band: [0.5, 0.85]}, elongated: {end: [narrower, 0.4]}, box: core}}
  label: {synonyms: [label, sticker, wrapper], rules: {upright: {texture: label}, elongated: {texture: label}, box: {texture: label}}}
  barcode: {synonyms: [barcode, bar code, upc, qr code], rules: {upright: {texture: barcode}, elongated: {texture: barcode}, box: {texture: barcode}}}
  limb: {synonyms: [arm, arms, leg, legs, ear, ears, paw, paws], rules: {upright: {protrusion: all}, elongated: {end: [narrower, 0.2]}, box: {protrusion: all}}}
  screen: {synonyms: [screen, display, lens], rules: {upright: {top: 0.3}, elongated: {end: [wider, 0.3]}, box: {top: 0.1}}}
  strap: {synonyms: [strap, cord, cable, string, chain, loop], rules: {upright: {protrusion: largest}, elongated: {end: [narrower, 0.2]}, box: {top: 0.2}}}
  cover: {synonyms: [canopy, shade], rules: {upright: {top: 0.5}, elongated: {end: [wider, 0.6]}, box: {top: 0.3}}}
intents:
  use:
    keywords: [use, cut, slice, chop, hammer, screw, stir, eat, drink, write, draw, brush, paint, dig, sweep, scrub, clean, wipe, fix, tighten, loosen, work, beat, whisk, flip, grate, peel, measure, play]
    desirable: [handle, body]
    undesirable: [blade, tip, head, bristles, bowl, nozzle, spout]
  pour:
    keywords: [pour, serve, decant, top up, fill my, fill the glass, empty, water the, drain]
    desirable: [handle, body]
    undesirable: [spout, nozzle, lid, cap, rim]
  open:
    keywords: [open, uncap, unscrew, unseal, uncork, lift the lid, take the lid off, lid off, remove the lid, take off the cap, cap off, twist off, screw off]
    desirable: [knob, cap, lid, tab]
    undesirable: [spout, nozzle]
  handover:
    keywords: [hand, pass, give, handover, hand over, to someone, to me, coworker, colleague, child, kid, safely, offer, deliver]
    desirable: [blade, tip, head, bristles, bowl, body]
    undesirable: [handle]
  label:
    keywords: [label, read, show, ingredients, hiding, text, logo, brand]
    desirable: [body, handle]
    undesirable: [label]
  scan:
    keywords: [barcode, bar code, scan, scanner, checkout, register, qr, upc]
    desirable: [body, handle]
    undesirable: [barcode]
  hang:
    keywords: [hang, hook, rack, peg]
    desirable: [body]
    undesirable: [handle]
  move:
    keywords: [move, carry, put, place, bring, fetch, pick up, lift, store, stack, shelf, tidy, away, set down, transport]
    desirable: [handle, body]
    undesirable: [blade, tip, spout, nozzle]
  press:
    keywords: [press, pull the trigger, squeeze the trigger, click, push the button, switch on, turn on, trigger]
    desirable: [trigger]
    undesirable: [nozzle, tip]
  spray:
    keywords: [spray, mist, spritz]
    desirable: [handle, body]
    undesirable: [nozzle]
objects:
  mug:
    description: a cup with a loop handle for hot drinks such as coffee or tea
    synonyms: [mug, cup, coffee mug, teacup]
    shape: upright
    footprint_m: [0.09, 0.16]  # diagonal of its extent on the table, resting as usual
    height_m: [0.07, 0.13]
    parts: {handle: {kind: handle, synonyms: [handle, grip], rule: {protrusion: looped}}, body: {kind: body, synonyms: [body, cup body, side], rule: core}}
    tasks:
      use: {desirable: [handle], undesirable: [body], keywords: [drink, sip, coffee, tea, carry, fill]}
      hang: {desirable: [body], undesirable: [handle], keywords: [hang, hook, rack]}
      handover: {desirable: [body], undesirable: [handle]}
  kettle:
    description: a pot with a handle, a spout and a lid for boiling water
    synonyms: [kettle, teakettle, electric kettle]
    shape: upright
    footprint_m: [0.18, 0.34]
    height_m: [0.14, 0.28]
    parts:
      handle: {kind: handle, synonyms: [handle, grip], rule: {protrusion: looped}}
      spout: {kind: spout, synonyms: [spout, nozzle, snout], rule: {protrusion: largest}}
      lid: {kind: lid, synonyms: [lid, cover, top], rule: {top: 0.12}}
      body: {kind: body, synonyms: [body], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [spout, lid], keywords: [pour, tea, serve, boil]}
      move: {desirable: [handle], undesirable: [spout], keywords: [move, carry, put, place, stove]}
      open: {desirable: [lid], undesirable: [spout], keywords: [open, lid, refill, remove the lid]}
      handover: {desirable: [body], undesirable: [handle]}
  pitcher:
    description: a tall jug with a handle and a pouring spout for water or juice
    synonyms: [pitcher, jug, carafe, flagon, ewer]
    shape: upright
    footprint_m: [0.15, 0.3]
    height_m: [0.15, 0.28]
    parts:
      handle: {kind: handle, synonyms: [handle, grip], rule: {protrusion: looped}}
      spout: {kind: spout, synonyms: [spout, lip], rule: {protrusion: largest}}
      lid: {kind: lid, synonyms: [lid, cover], rule: {top: 0.06}}
      body: {kind: body, synonyms: [body], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [spout], keywords: [pour, water, serve, fill]}
      open: {desirable: [lid], undesirable: [spout], keywords: [lid, open]}
      handover: {desirable: [body], undesirable: [handle]}
  knife:
    description: a kitchen tool with a handle and a sharp blade for cutting food
    synonyms: [knife, kitchen knife, chef's knife, butter knife, blade]
    shape: elongated
    footprint_m: [0.17, 0.34]
    height_m: [0.005, 0.03]
    parts: {handle: {kind: handle, synonyms: [handle, grip, hilt], rule: {end: [taller, 0.45]}}, blade: {kind: blade, synonyms: [blade, edge, cutting edge], rule: core}}
    tasks:
      use: {desirable: [handle], undesirable: [blade], keywords: [cut, slice, chop, spread, carve, dice]}
      handover: {desirable: [blade], undesirable: [handle]}
  hammer:
    description: a tool with a long handle and a heavy metal head for driving nails
    synonyms: [hammer, claw hammer]
    shape: elongated
    footprint_m: [0.2, 0.36]
    height_m: [0.02, 0.06]
    parts: {handle: {kind: handle, synonyms: [handle, grip, shaft], rule: core}, head: {kind: head, synonyms: [head, face, claw], rule: {end: [taller, 0.15]}}}
    tasks:
      use: {desirable: [handle], undesirable: [head], keywords: [nail, hammer, pound, hit, pull, strike]}
      handover: {desirable: [head], undesirable: [handle]}
  frying pan:
    description: a flat shallow pan with a long handle for frying food
    synonyms: [frying pan, pan, skillet, frypan]
    shape: upright
    footprint_m: [0.3, 0.5]
    height_m: [0.03, 0.08]
    parts: {pan: {kind: body, synonyms: [pan, bowl, cooking surface, body], rule: core}, handle: {kind: handle, synonyms: [handle, grip], rule: {protrusion: largest}}}
    tasks:
      use: {desirable: [handle], undesirable: [pan], keywords: [fry, flip, cook, saute, toss, egg, pancake]}
      handover: {desirable: [pan], undesirable: [handle]}
  spatula:
    description: a kitchen tool with a handle and a flat broad head for flipping food
    synonyms: [spatula, turner, flipper]
    shape: elongated
    footprint_m: [0.22, 0.36]
    height_m: [0.005, 0.04]
    parts: {handle: {kind: handle, synonyms: [handle, grip], rule: {end: [taller, 0.6]}}, head: {kind: head, synonyms: [head, blade, paddle], rule: core}}
    tasks:
      use: {desirable: [handle], undesirable: [head], keywords: [flip, scrape, turn, lift, burger, griddle]}
      handover: {desirable: [head], undesirable: [handle]}
  screwdriver:
    description: a tool with a handle and a thin metal shaft for turning screws
    synonyms: [screwdriver, screw driver]
    shape: elongated
    footprint_m: [0.12, 0.3]
    height_m: [0.015, 0.04]
    parts: {handle: {kind: handle, synonyms: [handle, grip], rule: {end: [taller, 0.5]}}, shaft: {kind: tip, synonyms: [shaft, tip, bit, blade], rule: core}}
    tasks:
      use: {desirable: [handle], undesirable: [shaft], keywords: [screw, tighten, loosen, undo, pry, turn]}
      handover: {desirable: [shaft], undesirable: [handle]}
  scissors:
    description: a cutting tool with two finger loops and two sharp blades
    synonyms: [scissors, shears, pair of scissors]
    shape: elongated
    footprint_m: [0.12, 0.22]
    height_m: [0.003, 0.02]
    parts: {finger loops: {kind: handle, synonyms: [finger loops, loops, handles, handle, finger holes, rings], rule: {end: [wider, 0.4]}}, blades: {kind: blade, synonyms: [blades, blade, edges, tips], rule: core}}
    tasks:
      use: {desirable: [finger loops], undesirable: [blades], keywords: [cut, trim, snip, open the package]}
      handover: {desirable: [blades], undesirable: [finger loops]}
  bottle:
    description: a narrow-necked container with a cap for drinks
    synonyms: [bottle, water bottle, wine bottle, soda bottle]
    shape: upright
    footprint_m: [0.06, 0.12]
    height_m: [0.15, 0.32]
    parts:
      cap: {kind: cap, synonyms: [cap, lid, top, cork], rule: {narrow_end: 0.1}}
      body: {kind: body, synonyms: [body, side, bottle body], rule: core}
      label: {kind: label, synonyms: [label, sticker, tag], rule: {texture: label}}
    tasks:
      use: {desirable: [body], undesirable: [cap], keywords: [pour, drink, sip]}
      label: {desirable: [body], undesirable: [label], keywords: [label, read, show, hiding, scan]}
      handover: {desirable: [body], undesirable: [cap]}
  soda can:
    description: a small aluminium drink can with a pull tab on top
    synonyms: [soda can, can of soda, coke can, beer can, drink can, soda, cola, cola can, can of cola, can of coke, can of beer, pop can, can of pop, soft drink, energy drink, fizzy drink]
    shape: upright
    footprint_m: [0.08, 0.12]
    height_m: [0.1, 0.14]
    parts: {body: {kind: body, synonyms: [body, side], rule: core}, pull tab: {kind: tab, synonyms: [pull tab, tab, ring pull, top], rule: {top: 0.04}}}
    tasks:
      use: {desirable: [body], undesirable: [pull tab], keywords: [open, drink, sip, shake, pour]}
      tab: {desirable: [pull tab], undesirable: [], keywords: [pull the tab, tab off, remove the tab, pull tab]}
      handover: {desirable: [body], undesirable: [pull tab]}
  soup can:
    description: a cylindrical tin food can with a paper label and a barcode
    synonyms: [soup can, can of soup, tin can, can, tin]
    shape: upright
    footprint_m: [0.09, 0.15]
    height_m: [0.08, 0.14]
    parts:
      body: {kind: body, synonyms: [body, side, rim], rule: core}
      label: {kind: label, synonyms: [label, wrapper, sticker], rule: {texture: label}}
      barcode: {kind: barcode, synonyms: [barcode, bar code, upc, code, qr code], rule: {texture: barcode}}
    tasks:
      use: {desirable: [label], undesirable: [], keywords: [put, store, pantry, place, stack, shelf]}
      scan: {desirable: [body], undesirable: [barcode], keywords: [barcode, scan, code, checkout]}
      read: {desirable: [body], undesirable: [label], keywords: [read, label, ingredients]}
      handover: {desirable: [body], undesirable: [barcode]}
  toothbrush:
    description: a small brush with a long handle and a bristle head for cleaning teeth
    synonyms: [toothbrush, tooth brush]
    shape: elongated
    footprint_m: [0.15, 0.22]
    height_m: [0.008, 0.03]
    parts: {handle: {kind: handle, synonyms: [handle, grip], rule: core}, head: {kind: bristles, synonyms: [head, bristles, brush head], rule: {end: [taller, 0.2]}}}
    tasks:
      use: {desirable: [handle], undesirable: [head], keywords: [brush, teeth, toothpaste, clean]}
      handover: {desirable: [head], undesirable: [handle]}
  wine glass:
    description: a drinking glass with a bowl on a thin stem and a round base
    synonyms: [wine glass, glass, goblet, champagne glass]
    shape: upright
    footprint_m: [0.07, 0.14]
    height_m: [0.15, 0.26]
    parts:
      base: {kind: base, synonyms: [base, foot], rule: {bottom: 0.06}}
      stem: {kind: handle, synonyms: [stem, neck], rule: {band: [0.06, 0.48]}}
      bowl: {kind: bowl, synonyms: [bowl, cup, rim], rule: core}
    tasks:
      use: {desirable: [stem], undesirable: [bowl], keywords: [drink, pour, toast, wine, sip, swirl]}
      clean: {desirable: [bowl], undesirable: [base], keywords: [clean the base, wipe the base, base]}
      handover: {desirable: [stem], undesirable: [bowl]}
  cooking pot:
    description: a deep round pot with two side handles and a lid for cooking soup
    synonyms: [cooking pot, pot, stockpot, casserole]
    shape: upright
    footprint_m: [0.2, 0.4]
    height_m: [0.1, 0.22]
    parts:
      side handles: {kind: handle, synonyms: [side handles, handles, handle, grips], rule: {protrusion: all}}
      lid knob: {kind: knob, synonyms: [lid knob, knob, lid handle], rule: {top: 0.16, inner: 0.3}}
      lid: {kind: lid, synonyms: [lid, cover], rule: {top: 0.3}}
      body: {kind: body, synonyms: [body, side], rule: core}
    tasks:
      use: {desirable: [side handles], undesirable: [lid], keywords: [carry, move, pour, lift, stove, drain]}
      check: {desirable: [lid knob], undesirable: [body], keywords: [check, inside, look, open, peek, stir]}
      handover: {desirable: [side handles], undesirable: [lid]}
  ladle:
    description: a long-handled spoon with a deep bowl for serving soup
    synonyms: [ladle, dipper, soup ladle]
    shape: elongated
    footprint_m: [0.25, 0.38]
    height_m: [0.03, 0.1]
    parts: {handle: {kind: handle, synonyms: [handle, grip], rule: core}, bowl: {kind: bowl, synonyms: [bowl, cup, scoop], rule: {end: [taller, 0.3]}}}
    tasks:
      use: {desirable: [handle], undesirable: [bowl], keywords: [serve, stir, scoop, ladle, soup, stew]}
      handover: {desirable: [bowl], undesirable: [handle]}
  flashlight:
    description: a hand-held electric torch with a barrel body and a lamp head
    synonyms: [flashlight, torch, flash light]
    shape: elongated
    footprint_m: [0.14, 0.26]
    height_m: [0.02, 0.06]
    parts: {barrel: {kind: handle, synonyms: [barrel, body, handle, grip], rule: core}, head: {kind: head, synonyms: [head, lens, bulb], rule: {end: [taller, 0.25]}}}
    tasks:
      use: {desirable: [barrel], undesirable: [head], keywords: [shine, light, illuminate, point, dark]}
      battery: {desirable: [head], undesirable: [], keywords: [battery, batteries, unscrew, replace]}
      handover: {desirable: [head], undesirable: [barrel]}
  spray bottle:
    description: a plastic bottle with a trigger and a spray nozzle for misting liquid
    synonyms: [spray bottle, sprayer, mister, spritzer, window cleaner, glass cleaner, cleaning spray, spray cleaner, surface spray, trigger spray, plant mister]
    shape: upright
    footprint_m: [0.08, 0.18]
    height_m: [0.2, 0.32]
    parts:
      nozzle: {kind: nozzle, synonyms: [nozzle, spout, tip, sprayer head], rule: {protrusion: largest, split: upper}}
      trigger: {kind: trigger, synonyms: [trigger, lever], rule: {protrusion: largest}}
      body: {kind: body, synonyms: [body, bottle, reservoir], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [nozzle], keywords: [spray, water, mist, plants, clean]}
      squeeze: {desirable: [trigger], undesirable: [nozzle], keywords: [squeeze, trigger, pull the trigger]}
      refill: {desirable: [body], undesirable: [trigger], keywords: [refill, fill, empty]}
      handover: {desirable: [body], undesirable: [nozzle]}
  power drill:
    description: an electric hand tool with a pistol grip, a battery and a chuck holding a drill bit
    synonyms: [power drill, drill, cordless drill, electric drill]
    shape: upright
    footprint_m: [0.15, 0.3]
    height_m: [0.15, 0.3]
    parts:
      chuck: {kind: tip, synonyms: [chuck, bit, drill bit, tip], rule: {protrusion: farthest, tip: 0.25}}
      battery: {kind: base, synonyms: [battery, battery pack, base], rule: {bottom: 0.2}}
      grip: {kind: handle, synonyms: [grip, handle, pistol grip], rule: {band: [0.2, 0.66]}}
      body: {kind: body, synonyms: [body, housing, motor], rule: core}
    tasks:
      use: {desirable: [grip], undesirable: [chuck], keywords: [drill, hole, screw, bore]}
      change: {desirable: [body], undesirable: [chuck], keywords: [change, bit, replace, swap]}
      handover: {desirable: [body], undesirable: [grip]}
  teddy bear:
    description: a soft stuffed toy bear with a head, arms and legs
    synonyms: [teddy bear, teddy, stuffed bear, plush bear, stuffed animal, bear]
    shape: upright
    footprint_m: [0.12, 0.35]
    height_m: [0.12, 0.35]
    parts:
      head: {kind: limb, synonyms: [head, face, ears], rule: {top: 0.3}}
      arms: {kind: limb, synonyms: [arms, arm, paw, paws], rule: {protrusion: highest}}
      legs: {kind: limb, synonyms: [legs, leg, feet, foot], rule: {protrusion: lowest}}
      body: {kind: body, synonyms: [body, torso, belly], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [head], keywords: [hug, cuddle, hold, carry, squeeze]}
      wave: {desirable: [arms], undesirable: [], keywords: [wave, arm, arms, paw]}
      head: {desirable: [head], undesirable: [], keywords: [by its head, by the head, head]}
      handover: {desirable: [body], undesirable: []}
  cereal box:
    description: a cardboard box of breakfast cereal with a barcode
    synonyms: [cereal box, box of cereal, cereal, box, carton]
    shape: box
    footprint_m: [0.15, 0.35]
    height_m: [0.2, 0.35]
    parts: {box: {kind: body, synonyms: [box, side, body, carton], rule: core}, barcode: {kind: barcode, synonyms: [barcode, bar code, upc, code, qr code], rule: {texture: barcode}}}
    tasks:
      use: {desirable: [box], undesirable: [], keywords: [put, shelf, store, place, move, stack]}
      scan: {desirable: [box], undesirable: [barcode], keywords: [barcode, scan, code, visible, pour, checkout]}
      handover: {desirable: [box], undesirable: []}
  spoon:
    description: an eating utensil with a handle and a small shallow bowl
    synonyms: [spoon, teaspoon, tablespoon]
    shape: elongated
    footprint_m: [0.12, 0.22]
    height_m: [0.005, 0.04]
    parts: {handle: {kind: handle, synonyms: [handle], rule: core}, bowl: {kind: bowl, synonyms: [bowl, head, scoop], rule: {end: [taller, 0.3]}}}
    tasks:
      use: {desirable: [handle], undesirable: [bowl], keywords: [eat, stir, scoop, taste, soup, coffee]}
      handover: {desirable: [bowl], undesirable: [handle]}
  wrench:
    description: a tool with a handle and jaws at its head for turning nuts and bolts
    synonyms: [wrench, spanner]
    shape: elongated
    footprint_m: [0.1, 0.3]
    height_m: [0.005, 0.025]
    parts: {handle: {kind: handle, synonyms: [handle, shaft, grip], rule: core}, head: {kind: head, synonyms: [head, jaw, jaws], rule: {end: [wider, 0.3]}}}
    tasks:
      use: {desirable: [handle], undesirable: [head], keywords: [tighten, loosen, undo, bolt, nut, turn]}
      handover: {desirable: [head], undesirable: [handle]}
  paintbrush:
    description: a brush with a handle and bristles for painting
    synonyms: [paintbrush, paint brush]
    shape: elongated
    footprint_m: [0.15, 0.3]
    height_m: [0.01, 0.03]
    parts: {handle: {kind: handle, synonyms: [handle], rule: core}, bristles: {kind: bristles, synonyms: [bristles, brush, tip, hairs], rule: {end: [wider, 0.3]}}}
    tasks:
      use: {desirable: [handle], undesirable: [bristles], keywords: [paint, dip, brush, wall, stroke]}
      handover: {desirable: [bristles], undesirable: [handle]}
