# OVAL-Grasp knowledge base: objects, their parts (with synonyms and geometric priors), and how
# tasks map to parts. Used by the embedded decomposer (roles) and the geometric segmenter (priors).
#
# footprint_m, height_m: the usual range of the object's extent on the table (xy diagonal) and its height
#        above it, resting as usual (segmenter prior for picking the object among several)
# shape: upright (stands on its base; parts by height and side protrusions) | elongated (lies
#        flat; parts along its long axis) | box
# part rules (segmenter priors, in the object's gravity-aligned frame):
#   core                       what no other rule claims (the main body)
#   top: f                     the top f of the height          bottom: f   the bottom f
#   band: [lo, hi]             a height band, fractions of the height
#   protrusion: sel            points outside the core's radius; sel = largest | smallest | highest | lowest |
#                              farthest | looped (returns to the body at its top) | all; optional tip: f keeps the outer f of it,
#                              split: upper | lower keeps the half above / below its median height
# Rules claim points in the order the parts are listed; core takes what is left.
#   end: [by, f]               one end of the long axis, f of the length; by = taller | shorter | wider | narrower (cross-section)
#   texture: barcode | label   visual parts found in the RGB image inside the object
# tasks: intents matched by keywords; "use" is the default, "handover" the generic hand-over.
version: 1
generic_intents:
  handover: [hand, pass, give, handover, safely, "hand over", "to someone", coworker, child]
objects:
  mug:
    synonyms: [mug, cup, coffee mug, teacup]
    shape: upright
    footprint_m: [0.09, 0.16]  # diagonal of its extent on the table, resting as usual
    height_m: [0.07, 0.13]
    parts: {handle: {synonyms: [handle, grip], rule: {protrusion: looped}}, body: {synonyms: [body, cup body, side], rule: core}}
    tasks:
      use: {desirable: [handle], undesirable: [body], keywords: [drink, sip, coffee, tea, carry, fill]}
      hang: {desirable: [body], undesirable: [handle], keywords: [hang, hook, rack]}
      handover: {desirable: [body], undesirable: [handle]}
  kettle:
    synonyms: [kettle, teakettle, teapot]
    shape: upright
    footprint_m: [0.18, 0.34]
    height_m: [0.14, 0.28]
    parts:
      handle: {synonyms: [handle, grip], rule: {protrusion: looped}}
      spout: {synonyms: [spout, nozzle, snout], rule: {protrusion: largest}}
      lid: {synonyms: [lid, cover, top], rule: {top: 0.12}}
      body: {synonyms: [body], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [spout, lid], keywords: [pour, tea, serve, boil]}
      move: {desirable: [handle], undesirable: [spout], keywords: [move, carry, put, place, stove]}
      open: {desirable: [lid], undesirable: [spout], keywords: [open, lid, refill, remove the lid]}
      handover: {desirable: [body], undesirable: [handle]}
  pitcher:
    synonyms: [pitcher, jug, carafe]
    shape: upright
    footprint_m: [0.15, 0.3]
    height_m: [0.15, 0.28]
    parts:
      handle: {synonyms: [handle, grip], rule: {protrusion: looped}}
      spout: {synonyms: [spout, lip], rule: {protrusion: largest}}
      lid: {synonyms: [lid, cover], rule: {top: 0.06}}
      body: {synonyms: [body], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [spout], keywords: [pour, water, serve, fill]}
      open: {desirable: [lid], undesirable: [spout], keywords: [lid, open]}
      handover: {desirable: [body], undesirable: [handle]}
  knife:
    synonyms: [knife, kitchen knife, chef's knife, butter knife, blade]
    shape: elongated
    footprint_m: [0.17, 0.34]
    height_m: [0.005, 0.03]
    parts: {handle: {synonyms: [handle, grip, hilt], rule: {end: [taller, 0.45]}}, blade: {synonyms: [blade, edge, cutting edge], rule: core}}
    tasks:
      use: {desirable: [handle], undesirable: [blade], keywords: [cut, slice, chop, spread, carve, dice]}
      handover: {desirable: [blade], undesirable: [handle]}
  hammer:
    synonyms: [hammer, mallet]
    shape: elongated
    footprint_m: [0.2, 0.36]
    height_m: [0.02, 0.06]
    parts: {handle: {synonyms: [handle, grip, shaft], rule: core}, head: {synonyms: [head, face, claw], rule: {end: [taller, 0.15]}}}
    tasks:
      use: {desirable: [handle], undesirable: [head], keywords: [nail, hammer, pound, hit, pull, strike]}
      handover: {desirable: [head], undesirable: [handle]}
  frying pan:
    synonyms: [frying pan, pan, skillet, frypan]
    shape: upright
    footprint_m: [0.3, 0.5]
    height_m: [0.03, 0.08]
    parts: {pan: {synonyms: [pan, bowl, cooking surface, body], rule: core}, handle: {synonyms: [handle, grip], rule: {protrusion: largest}}}
    tasks:
      use: {desirable: [handle], undesirable: [pan], keywords: [fry, flip, cook, saute, toss, egg, pancake]}
      handover: {desirable: [pan], undesirable: [handle]}
  spatula:
    synonyms: [spatula, turner, flipper]
    shape: elongated
    footprint_m: [0.22, 0.36]
    height_m: [0.005, 0.04]
    parts: {handle: {synonyms: [handle, grip], rule: {end: [taller, 0.6]}}, head: {synonyms: [head, blade, paddle], rule: core}}
    tasks:
      use: {desirable: [handle], undesirable: [head], keywords: [flip, scrape, turn, lift, burger, griddle]}
      handover: {desirable: [head], undesirable: [handle]}
  screwdriver:
    synonyms: [screwdriver, screw driver]
    shape: elongated
    footprint_m: [0.12, 0.3]
    height_m: [0.015, 0.04]
    parts: {handle: {synonyms: [handle, grip], rule: {end: [taller, 0.5]}}, shaft: {synonyms: [shaft, tip, bit, blade], rule: core}}
    tasks:
      use: {desirable: [handle], undesirable: [shaft], keywords: [screw, tighten, loosen, pry, turn]}
      handover: {desirable: [shaft], undesirable: [handle]}
  scissors:
    synonyms: [scissors, shears, pair of scissors]
    shape: elongated
    footprint_m: [0.12, 0.22]
    height_m: [0.003, 0.02]
    parts: {finger loops: {synonyms: [finger loops, loops, handles, handle, finger holes, rings], rule: {end: [wider, 0.4]}}, blades: {synonyms: [blades, blade, edges, tips], rule: core}}
    tasks:
      use: {desirable: [finger loops], undesirable: [blades], keywords: [cut, trim, snip, open the package]}
      handover: {desirable: [blades], undesirable: [finger loops]}
  bottle:
    synonyms: [bottle, water bottle, wine bottle, soda bottle]
    shape: upright
    footprint_m: [0.06, 0.12]
    height_m: [0.15, 0.32]
    parts:
      cap: {synonyms: [cap, lid, top, cork], rule: {top: 0.1}}
      body: {synonyms: [body, side, bottle body], rule: core}
      label: {synonyms: [label, sticker, tag], rule: {texture: label}}
    tasks:
      use: {desirable: [body], undesirable: [cap], keywords: [open, pour, drink, unscrew, uncap]}
      label: {desirable: [body], undesirable: [label], keywords: [label, read, show, hiding, scan]}
      handover: {desirable: [body], undesirable: [cap]}
  soda can:
    synonyms: [soda can, can of soda, coke can, beer can, drink can, soda]
    shape: upright
    footprint_m: [0.08, 0.12]
    height_m: [0.1, 0.14]
    parts: {body: {synonyms: [body, side], rule: core}, pull tab: {synonyms: [pull tab, tab, ring pull, top], rule: {top: 0.04}}}
    tasks:
      use: {desirable: [body], undesirable: [pull tab], keywords: [open, drink, sip, shake, pour]}
      tab: {desirable: [pull tab], undesirable: [], keywords: [pull the tab, tab off, remove the tab, pull tab]}
      handover: {desirable: [body], undesirable: [pull tab]}
  soup can:
    synonyms: [soup can, can of soup, tin can, can, tin]
    shape: upright
    footprint_m: [0.09, 0.15]
    height_m: [0.08, 0.14]
    parts:
      body: {synonyms: [body, side, rim], rule: core}
      label: {synonyms: [label, wrapper, sticker], rule: {texture: label}}
      barcode: {synonyms: [barcode, bar code, upc, code, qr code], rule: {texture: barcode}}
    tasks:
      use: {desirable: [label], undesirable: [], keywords: [put, store, pantry, place, stack, shelf]}
      scan: {desirable: [body], undesirable: [barcode], keywords: [barcode, scan, code, checkout]}
      read: {desirable: [body], undesirable: [label], keywords: [read, label, ingredients]}
      handover: {desirable: [body], undesirable: [barcode]}
  toothbrush:
    synonyms: [toothbrush, tooth brush]
    shape: elongated
    footprint_m: [0.15, 0.22]
    height_m: [0.008, 0.03]
    parts: {handle: {synonyms: [handle, grip], rule: core}, head: {synonyms: [head, bristles, brush head], rule: {end: [taller, 0.2]}}}
    tasks:
      use: {desirable: [handle], undesirable: [head], keywords: [brush, teeth, toothpaste, clean]}
      handover: {desirable: [head], undesirable: [handle]}
  wine glass:
    synonyms: [wine glass, glass, goblet, champagne glass]
    shape: upright
    footprint_m: [0.07, 0.14]
    height_m: [0.15, 0.26]
    parts:
      base: {synonyms: [base, foot], rule: {bottom: 0.06}}
      stem: {synonyms: [stem, neck], rule: {band: [0.06, 0.48]}}
      bowl: {synonyms: [bowl, cup, rim], rule: core}
    tasks:
      use: {desirable: [stem], undesirable: [bowl], keywords: [drink, pour, toast, wine, sip, swirl]}
      clean: {desirable: [bowl], undesirable: [base], keywords: [clean the base, wipe the base, base]}
      handover: {desirable: [stem], undesirable: [bowl]}
  cooking pot:
    synonyms: [cooking pot, pot, saucepan, stockpot, casserole]
    shape: upright
    footprint_m: [0.2, 0.4]
    height_m: [0.1, 0.22]
    parts:
      side handles: {synonyms: [side handles, handles, handle, grips], rule: {protrusion: all}}
      lid knob: {synonyms: [lid knob, knob, lid handle], rule: {top: 0.16, inner: 0.3}}
      lid: {synonyms: [lid, cover], rule: {top: 0.3}}
      body: {synonyms: [body, side], rule: core}
    tasks:
      use: {desirable: [side handles], undesirable: [lid], keywords: [carry, move, pour, lift, stove, drain]}
      check: {desirable: [lid knob], undesirable: [body], keywords: [check, inside, look, open, peek, stir]}
      handover: {desirable: [side handles], undesirable: [lid]}
  ladle:
    synonyms: [ladle, scoop, dipper]
    shape: elongated
    footprint_m: [0.25, 0.38]
    height_m: [0.03, 0.1]
    parts: {handle: {synonyms: [handle, grip], rule: core}, bowl: {synonyms: [bowl, cup, scoop], rule: {end: [taller, 0.3]}}}
    tasks:
      use: {desirable: [handle], undesirable: [bowl], keywords: [serve, stir, scoop, ladle, soup, stew]}
      handover: {desirable: [bowl], undesirable: [handle]}
  flashlight:
    synonyms: [flashlight, torch, flash light]
    shape: elongated
    footprint_m: [0.14, 0.26]
    height_m: [0.02, 0.06]
    parts: {barrel: {synonyms: [barrel, body, handle, grip], rule: core}, head: {synonyms: [head, lens, bulb], rule: {end: [taller, 0.25]}}}
    tasks:
      use: {desirable: [barrel], undesirable: [head], keywords: [shine, light, illuminate, point, dark]}
      battery: {desirable: [head], undesirable: [], keywords: [battery, batteries, unscrew, replace]}
      handover: {desirable: [head], undesirable: [barrel]}
  spray bottle:
    synonyms: [spray bottle, sprayer, mister, spritzer]
    shape: upright
    footprint_m: [0.08, 0.18]
    height_m: [0.2, 0.32]
    parts:
      nozzle: {synonyms: [nozzle, spout, tip, sprayer head], rule: {protrusion: largest, split: upper}}
      trigger: {synonyms: [trigger, lever], rule: {protrusion: largest}}
      body: {synonyms: [body, bottle, reservoir], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [nozzle], keywords: [spray, water, mist, plants, clean]}
      squeeze: {desirable: [trigger], undesirable: [nozzle], keywords: [squeeze, trigger, pull the trigger]}
      refill: {desirable: [body], undesirable: [trigger], keywords: [refill, fill, empty]}
      handover: {desirable: [body], undesirable: [nozzle]}
  power drill:
    synonyms: [power drill, drill, cordless drill, electric drill]
    shape: upright
    footprint_m: [0.15, 0.3]
    height_m: [0.15, 0.3]
    parts:
      chuck: {synonyms: [chuck, bit, drill bit, tip], rule: {protrusion: farthest, tip: 0.25}}
      battery: {synonyms: [battery, battery pack, base], rule: {bottom: 0.2}}
      grip: {synonyms: [grip, handle, pistol grip], rule: {band: [0.2, 0.66]}}
      body: {synonyms: [body, housing, motor], rule: core}
    tasks:
      use: {desirable: [grip], undesirable: [chuck], keywords: [drill, hole, screw, bore]}
      change: {desirable: [body], undesirable: [chuck], keywords: [change, bit, replace, swap]}
      handover: {desirable: [body], undesirable: [grip]}
  teddy bear:
    synonyms: [teddy bear, teddy, stuffed bear, plush bear, stuffed animal, bear]
    shape: upright
    footprint_m: [0.12, 0.35]
    height_m: [0.12, 0.35]
    parts:
      head: {synonyms: [head, face, ears], rule: {top: 0.3}}
      arms: {synonyms: [arms, arm, paw, paws], rule: {protrusion: highest}}
      legs: {synonyms: [legs, leg, feet, foot], rule: {protrusion: lowest}}
      body: {synonyms: [body, torso, belly], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [head], keywords: [hug, cuddle, hold, carry, squeeze]}
      wave: {desirable: [arms], undesirable: [], keywords: [wave, arm, arms, paw]}
      head: {desirable: [head], undesirable: [], keywords: [by its head, by the head, head]}
      handover: {desirable: [body], undesirable: []}
  cereal box:
    synonyms: [cereal box, box of cereal, cereal, box, carton]
    shape: box
    footprint_m: [0.15, 0.35]
    height_m: [0.2, 0.35]
    parts: {box: {synonyms: [box, side, body, carton], rule: core}, barcode: {synonyms: [barcode, bar code, upc, code, qr code], rule: {texture: barcode}}}
    tasks:
      use: {desirable: [box], undesirable: [], keywords: [put, shelf, store, place, move, stack]}
      scan: {desirable: [box], undesirable: [barcode], keywords: [barcode, scan, code, visible, pour, checkout]}
      handover: {desirable: [box], undesirable: []}
  spoon:
    synonyms: [spoon, teaspoon, tablespoon]
    shape: elongated
    footprint_m: [0.12, 0.22]
    height_m: [0.005, 0.04]
    parts: {handle: {synonyms: [handle], rule: core}, bowl: {synonyms: [bowl, head, scoop], rule: {end: [taller, 0.3]}}}
    tasks:
      use: {desirable: [handle], undesirable: [bowl], keywords: [eat, stir, scoop, taste, soup, coffee]}
      handover: {desirable: [bowl], undesirable: [handle]}
  wrench:
    synonyms: [wrench, spanner]
    shape: elongated
    footprint_m: [0.1, 0.3]
    height_m: [0.005, 0.025]
    parts: {handle: {synonyms: [handle, shaft, grip], rule: core}, head: {synonyms: [head, jaw, jaws], rule: {end: [wider, 0.3]}}}
    tasks:
      use: {desirable: [handle], undesirable: [head], keywords: [tighten, loosen, bolt, nut, turn]}
      handover: {desirable: [head], undesirable: [handle]}
  paintbrush:
    synonyms: [paintbrush, paint brush]
    shape: elongated
    footprint_m: [0.15, 0.3]
    height_m: [0.01, 0.03]
    parts: {handle: {synonyms: [handle], rule: core}, bristles: {synonyms: [bristles, brush, tip, hairs], rule: {end: [wider, 0.3]}}}
    tasks:
      use: {desirable: [handle], undesirable: [bristles], keywords: [paint, dip, brush, wall, stroke]}
      handover: {desirable: [bristles], undesirable: [handle]}
