# Held-out decomposer set (DEV 3), written 2026-12-17 without access to the matcher or the knowledge base.
# For tuning. Disjoint in task texts from the other sets.
# Conventions: "hand over safely" = the robot holds the working/dangerous end so the person receives the handle;
# "hang X by its handle/loop" = the robot keeps the hanging feature free; "show/scan" = keep label/barcode free.

# ---------------------------------------------------------------- outside the suite: kitchen
- task: "could you whip the cream with the egg beater, please"
  object: [whisk, egg beater, balloon whisk, beater]
  desirable: [handle, grip]
  avoid: [wires, head, loops, balloon, beaters]
  outside_suite: true
- task: "pour me a cuppa from grandma's brown teapot"
  object: [teapot, tea pot]
  desirable: [handle]
  avoid: [spout, lid, knob]
  outside_suite: true
- task: "flip the sausages on the barbecue with the tongs"
  object: [tongs, kitchen tongs, barbecue tongs, bbq tongs]
  desirable: [handle, handles, grip, arms]
  avoid: [tips, jaws, pincers, head, ends]
  outside_suite: true
- task: "roll out the pie dough"
  object: [rolling pin, pin]
  desirable: [handles, handle, ends, grips]
  avoid: [roller, barrel, body, cylinder]
  outside_suite: true
- task: "scoop two balls of vanilla ice cream into the cone"
  object: [ice cream scoop, ice-cream scoop, scoop, scooper]
  desirable: [handle, grip]
  avoid: [bowl, head, scoop, cup]
  outside_suite: true
- task: "chop through the pork ribs with the cleaver"
  object: [cleaver, meat cleaver, chopper, knife]
  desirable: [handle, grip]
  avoid: [blade, edge, cutting edge]
  outside_suite: true
- task: "hand the meat cleaver to the butcher safely"
  object: [cleaver, meat cleaver, chopper, knife]
  desirable: [blade, spine, back, flat of the blade]
  avoid: [handle, grip]
  outside_suite: true
- task: "unscrew the lid of the thermos"
  object: [thermos, thermos flask, flask, vacuum flask]
  desirable: [lid, cap, cup, top]
  avoid: []
  outside_suite: true
- task: "peel these carrots for the stew"
  object: [peeler, vegetable peeler, potato peeler]
  desirable: [handle, grip]
  avoid: [blade, edge]
  outside_suite: true
- task: "pop the cap off my beer with the bottle opener"
  object: [bottle opener, opener, church key]
  desirable: [handle, grip, body]
  avoid: [head, lip, hook, opening, ring]
  outside_suite: true
- task: "pour the coffee from the cafetière"
  object: [french press, cafetière, cafetiere, coffee press, press pot]
  desirable: [handle]
  avoid: [spout, plunger, lid, knob]
  outside_suite: true
- task: "carry the bowl of hot soup to the table"
  object: [bowl, soup bowl]
  desirable: [side, sides, base, bottom, body, outside]
  avoid: [inside, interior, contents]
  outside_suite: true
- task: "clear the dirty dinner plate off the table"
  object: [plate, dinner plate, dish]
  desirable: [rim, edge, side, base, underside]
  avoid: [centre, center, middle, surface]
  outside_suite: true
- task: "hand me a fork for my salad"
  object: [fork, dinner fork, table fork]
  desirable: [head, tines, neck]
  avoid: [handle]
  outside_suite: true

# ---------------------------------------------------------------- outside the suite: workshop / office
- task: "bend the end of the wire into a loop with the needle-nose pliers"
  object: [pliers, needle-nose pliers, long-nose pliers, needle nose pliers]
  desirable: [handles, handle, grips]
  avoid: [jaws, jaw, tips, nose]
  outside_suite: true
- task: "knock the tent pegs in with the rubber mallet"
  object: [mallet, rubber mallet]
  desirable: [handle, grip, shaft]
  avoid: [head, face]
  outside_suite: true
- task: "saw this plank in half for me"
  object: [saw, handsaw, hand saw, panel saw]
  desirable: [handle, grip]
  avoid: [blade, teeth]
  outside_suite: true
- task: "staple these three pages together"
  object: [stapler]
  desirable: [top, body, arm, handle, base, back]
  avoid: []
  outside_suite: true
- task: "seal the parcel with the brown packing tape"
  object: [tape gun, tape dispenser, packing tape, tape]
  desirable: [handle, grip, body]
  avoid: [blade, teeth, cutter, serrated edge, edge]
  outside_suite: true
- task: "pass me the box cutter, blade away from me"
  object: [utility knife, box cutter, stanley knife, craft knife, knife]
  desirable: [blade end, head, front, nose, blade]
  avoid: [handle, grip, body]
  outside_suite: true
- task: "measure how wide the window is"
  object: [tape measure, measuring tape, tape]
  desirable: [case, body, housing]
  avoid: [tape, blade, hook, end, tip]
  outside_suite: true
- task: "snip the zip ties off the cable with the side cutters"
  object: [side cutters, wire cutters, diagonal cutters, cutters, snips, pliers]
  desirable: [handles, handle, grips]
  avoid: [jaws, blades, cutting edge, tips]
  outside_suite: true
- task: "jot this phone number down with the biro"
  object: [pen, ballpoint pen, biro, ballpoint]
  desirable: [body, barrel, shaft, grip]
  avoid: [tip, point, nib]
  outside_suite: true
- task: "pull the lid off the green felt-tip"
  object: [felt-tip pen, felt tip, marker, felt-tip, pen]
  desirable: [cap, lid]
  avoid: []
  outside_suite: true
- task: "punch two holes in this sheet for the binder"
  object: [hole punch, paper punch, puncher]
  desirable: [lever, handle, arm, top, base]
  avoid: [slot, paper slot]
  outside_suite: true
- task: "open this envelope with the letter opener"
  object: [letter opener, paper knife]
  desirable: [handle, grip, hilt]
  avoid: [blade, tip, edge, point]
  outside_suite: true
- task: "scan the barcode on the back of the library book"
  object: [book, library book]
  desirable: [spine, cover, sides, top, edges, front]
  avoid: [barcode, label, sticker]
  outside_suite: true

# ---------------------------------------------------------------- outside the suite: bathroom / household
- task: "brush my hair, it's all tangled"
  object: [hairbrush, hair brush, brush, paddle brush]
  desirable: [handle, grip]
  avoid: [bristles, head, pins, pad]
  outside_suite: true
- task: "shave off my stubble with the safety razor"
  object: [razor, safety razor, shaver]
  desirable: [handle, grip]
  avoid: [blade, blades, head, cartridge]
  outside_suite: true
- task: "squeeze some toothpaste onto my brush"
  object: [toothpaste, toothpaste tube, tube]
  desirable: [body, tube, bottom, end, crimp, back end]
  avoid: [nozzle, opening, mouth, tip, neck]
  outside_suite: true
- task: "spritz a bit of hairspray on my fringe"
  object: [hairspray, hair spray, aerosol can, spray can, aerosol]
  desirable: [body, side, can, cylinder]
  avoid: [nozzle, outlet, spray head]
  outside_suite: true
- task: "dry my hair with the blow dryer"
  object: [hair dryer, hairdryer, blow dryer, blow-dryer, dryer]
  desirable: [handle, grip]
  avoid: [nozzle, outlet, vent, intake, air inlet, barrel]
  outside_suite: true
- task: "sweep the crumbs off the kitchen floor"
  object: [broom, brush, sweeping brush]
  desirable: [handle, stick, pole, shaft]
  avoid: [bristles, head]
  outside_suite: true
- task: "give the rug in the lounge a quick hoover"
  object: [vacuum cleaner, vacuum, hoover]
  desirable: [handle, grip, wand]
  avoid: [head, nozzle, brush head, floor head]
  outside_suite: true
- task: "iron the creases out of my shirt"
  object: [iron, clothes iron, steam iron]
  desirable: [handle]
  avoid: [soleplate, plate, base, bottom]
  outside_suite: true
- task: "pass me my specs, please"
  object: [glasses, spectacles, specs, eyeglasses]
  desirable: [frame, bridge, temples, arms, hinge]
  avoid: [lenses, lens]
  outside_suite: true
- task: "it's raining, put the brolly up"
  object: [umbrella, brolly]
  desirable: [handle, grip, shaft]
  avoid: [canopy, tip, ribs, ferrule]
  outside_suite: true
- task: "unlock the front door for me"
  object: [key, door key, house key]
  desirable: [head, bow, top]
  avoid: [blade, teeth, bit, shaft]
  outside_suite: true
- task: "light the birthday candles with the long lighter"
  object: [lighter, long lighter, candle lighter, barbecue lighter, utility lighter]
  desirable: [handle, grip, trigger, body]
  avoid: [nozzle, tip, barrel, wand]
  outside_suite: true
- task: "hold the parcel so the camera can read the QR code"
  object: [parcel, package, box, cardboard box]
  desirable: [box, sides, side, edges, corners, body, bottom]
  avoid: [label, qr code, code, shipping label]
  outside_suite: true

# ---------------------------------------------------------------- outside the suite: garden
- task: "help me water the ferns"
  object: [watering can, watering pot]
  desirable: [handle, top handle, rear handle]
  avoid: [spout, rose, nozzle, opening]
  outside_suite: true
- task: "prune the rose bush with the secateurs"
  object: [secateurs, pruning shears, pruners, garden shears, shears, clippers]
  desirable: [handles, handle, grips]
  avoid: [blades, blade, jaws, tips]
  outside_suite: true
- task: "rake the leaves into a pile by the shed"
  object: [rake, leaf rake, garden rake]
  desirable: [handle, shaft, pole]
  avoid: [tines, head, teeth, prongs]
  outside_suite: true
- task: "hand me the garden spade, please"
  object: [spade, shovel, garden spade]
  desirable: [blade, head, neck, shaft]
  avoid: [handle, grip, d-handle]
  outside_suite: true
- task: "split this log with the hatchet"
  object: [hatchet, axe, ax, hand axe]
  desirable: [handle, grip, haft]
  avoid: [blade, head, edge, bit]
  outside_suite: true
- task: "pass the axe to the woodcutter safely"
  object: [axe, ax, hatchet]
  desirable: [head, poll, cheek]
  avoid: [handle, haft, grip, edge, blade]
  outside_suite: true

# ---------------------------------------------------------------- outside the suite: lab
- task: "pipette ten microlitres into the first tube"
  object: [pipette, micropipette]
  desirable: [body, handle, grip, barrel, plunger]
  avoid: [tip, nozzle, shaft, cone]
  outside_suite: true
- task: "pour the solution from the beaker into the cylinder"
  object: [beaker, glass beaker]
  desirable: [body, side, sides, base]
  avoid: [spout, lip, rim, opening]
  outside_suite: true

# ---------------------------------------------------------------- outside the suite: groceries (labels, barcodes)
- task: "show the nutrition label on the mustard bottle"
  object: [mustard bottle, mustard, bottle, squeeze bottle]
  desirable: [cap, lid, top, base, bottom, neck]
  avoid: [label]
  outside_suite: true
- task: "scan the jar of peanut butter at the till"
  object: [jar, peanut butter jar, peanut butter]
  desirable: [lid, cap, body, base, bottom]
  avoid: [label, barcode]
  outside_suite: true
- task: "open the jar of pickles for me"
  object: [jar, pickle jar, pickles]
  desirable: [lid, cap]
  avoid: []
  outside_suite: true
- task: "open the tin of tomatoes with the can opener"
  object: [can opener, tin opener]
  desirable: [handles, handle, arms, key, knob, turning key]
  avoid: [blade, cutting wheel, wheel, cutter]
  outside_suite: true

# ---------------------------------------------------------------- suite types, new phrasings
- task: "the water's boiled, pour it into the teapot"
  object: [kettle, electric kettle]
  desirable: [handle]
  avoid: [spout, lid, body]
  outside_suite: false
- task: "pass me my World's Best Dad mug"
  object: [mug, cup, coffee mug]
  desirable: [body, side, base]
  avoid: [handle, rim]
  outside_suite: false
- task: "top up the glasses from the flagon"
  object: [pitcher, jug, flagon]
  desirable: [handle]
  avoid: [spout, lip, rim]
  outside_suite: false
- task: "slice the tomatoes thinly for the sandwich"
  object: [knife, kitchen knife, paring knife, chef's knife]
  desirable: [handle, grip]
  avoid: [blade, edge, tip]
  outside_suite: false
- task: "give the chef her paring knife"
  object: [knife, paring knife]
  desirable: [blade, spine, flat of the blade]
  avoid: [handle, grip]
  outside_suite: false
- task: "hand the claw hammer up to me on the ladder"
  object: [hammer, claw hammer]
  desirable: [head]
  avoid: [handle, grip]
  outside_suite: false
- task: "I want to hang this painting, knock a nail into the wall"
  object: [hammer, claw hammer]
  desirable: [handle, grip, shaft]
  avoid: [head, face, claw]
  outside_suite: false
- task: "fry me an egg in the skillet"
  object: [frying pan, skillet, pan]
  desirable: [handle]
  avoid: [body, rim, base, cooking surface, surface]
  outside_suite: false
- task: "flip the burgers over before they burn"
  object: [spatula, turner, fish slice, flipper]
  desirable: [handle]
  avoid: [blade, head, paddle, flipper]
  outside_suite: false
- task: "I need to tighten this screw on the cupboard door"
  object: [screwdriver, phillips screwdriver]
  desirable: [handle, grip]
  avoid: [tip, shaft, blade, bit]
  outside_suite: false
- task: "hand the electrician the screwdriver"
  object: [screwdriver]
  desirable: [shaft, blade, tip, bit, metal end]
  avoid: [handle, grip]
  outside_suite: false
- task: "snip the tag off my new shirt"
  object: [scissors]
  desirable: [finger loops, handles, handle, loops, rings]
  avoid: [blades, blade, tips]
  outside_suite: false
- task: "give my red scissors to the kid"
  object: [scissors]
  desirable: [blades, blade, closed blades]
  avoid: [handles, finger loops, loops, handle, rings]
  outside_suite: false
- task: "could you open my sports bottle?"
  object: [bottle, water bottle, sports bottle]
  desirable: [cap, lid, top]
  avoid: []
  outside_suite: false
- task: "read me what's written on the tin of beans"
  object: [can, tin, bean can, soup can]
  desirable: [top, bottom, base, lid, body]
  avoid: [label]
  outside_suite: false
- task: "chuck me a can of fizzy pop"
  object: [soda can, can, pop can, soda]
  desirable: [body, side]
  avoid: [top, tab, rim, opening]
  outside_suite: false
- task: "brush the dog's teeth with the little toothbrush"
  object: [toothbrush]
  desirable: [handle]
  avoid: [bristles, head]
  outside_suite: false
- task: "swirl the red wine around in the goblet"
  object: [wine glass, glass, goblet]
  desirable: [stem, base, foot]
  avoid: [rim, bowl]
  outside_suite: false
- task: "bring the stockpot of chili over to the table"
  object: [cooking pot, pot, stock pot, stockpot]
  desirable: [handles, handle, side handles]
  avoid: [lid, rim, body, base]
  outside_suite: false
- task: "serve the soup with the dipper"
  object: [ladle, dipper]
  desirable: [handle]
  avoid: [bowl, cup, head]
  outside_suite: false
- task: "switch on the torch, the power's gone out"
  object: [flashlight, torch]
  desirable: [body, handle, barrel, switch, grip]
  avoid: [lens, head, bulb]
  outside_suite: false
- task: "spritz the window cleaner on the bathroom mirror"
  object: [spray bottle, window cleaner, cleaning spray, spray]
  desirable: [trigger, neck, handle, grip]
  avoid: [nozzle, tip]
  outside_suite: false
- task: "put a hole through this plank for the bolt"
  object: [power drill, drill, cordless drill]
  desirable: [handle, grip, trigger]
  avoid: [chuck, bit, drill bit]
  outside_suite: false
- task: "give the drill to the electrician"
  object: [power drill, drill, cordless drill]
  desirable: [body, top, housing, motor housing, back]
  avoid: [handle, grip, trigger]
  outside_suite: false
- task: "give the baby her teddy"
  object: [teddy bear, teddy, stuffed bear, stuffed animal, soft toy]
  desirable: [body, torso, belly, back]
  avoid: [face, eyes]
  outside_suite: false
- task: "pour me a bowl of cornflakes"
  object: [cereal box, box, cornflakes box, cornflakes]
  desirable: [body, side, sides]
  avoid: [opening, top, flap, spout]
  outside_suite: false
- task: "feed the baby her porridge"
  object: [spoon, baby spoon, teaspoon]
  desirable: [handle]
  avoid: [bowl, head]
  outside_suite: false
- task: "loosen the nut under the sink with the spanner"
  object: [wrench, spanner]
  desirable: [handle, shaft, grip]
  avoid: [jaws, jaw, head]
  outside_suite: false
- task: "pass me the adjustable spanner, would you?"
  object: [wrench, spanner, adjustable wrench, adjustable spanner, shifter]
  desirable: [head, jaws, jaw]
  avoid: [handle, shaft, grip]
  outside_suite: false
- task: "paint the garden fence"
  object: [paintbrush, paint brush, brush, fence brush]
  desirable: [handle]
  avoid: [bristles, head, tip, ferrule]
  outside_suite: false

# ---------------------------------------------------------------- abstain: no graspable object
- task: "what time is it?"
  object: null
  outside_suite: true
- task: "sing me a song, please"
  object: null
  outside_suite: true
- task: "tell me a joke about robots"
  object: null
  outside_suite: true
- task: "what's the weather like outside?"
  object: null
  outside_suite: true
- task: "please be quiet for a minute"
  object: null
  outside_suite: true
- task: "pick up the rainbow"
  object: null
  outside_suite: true
- task: "hold the moon still for me"
  object: null
  outside_suite: true
- task: "lift the house off its foundations"
  object: null
  outside_suite: true
