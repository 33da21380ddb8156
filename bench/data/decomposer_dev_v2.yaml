# Held-out decomposer set (DEV), written 2026-12-16 without access to the matcher or the knowledge base.
# For tuning. Disjoint in task texts from decomposer_test_v2.yaml.
# Conventions: "hand over safely" = the robot holds the working/dangerous end so the person receives the handle;
# "hang X by its handle/loop" = the robot keeps the hanging feature free; "show/scan" = keep label/barcode free.

# ---------------------------------------------------------------- outside the suite: kitchen
- task: "mix the pancake batter with the whisk"
  object: [whisk, balloon whisk]
  desirable: [handle, grip]
  avoid: [wires, head, loops, balloon]
  outside_suite: true
- task: "pour the chamomile tea from the teapot into both cups"
  object: [teapot, tea pot]
  desirable: [handle]
  avoid: [spout, lid, knob]
  outside_suite: true
- task: "serve the spaghetti with the tongs"
  object: [tongs, kitchen tongs, spaghetti tongs]
  desirable: [handle, handles, grip]
  avoid: [tips, jaws, pincers, head]
  outside_suite: true
- task: "grate a carrot on the box grater"
  object: [grater, box grater]
  desirable: [handle, grip, top]
  avoid: [blade, blades, grating surface, surface, holes, face]
  outside_suite: true
- task: "pull the cork out of the wine with the wine opener"
  object: [corkscrew, wine opener]
  desirable: [handle, grip, top, arms, wings]
  avoid: [screw, worm, spiral, tip]
  outside_suite: true
- task: "flatten the chicken breast with the meat mallet"
  object: [meat mallet, mallet, meat tenderizer]
  desirable: [handle, grip]
  avoid: [head, face]
  outside_suite: true
- task: "strain the loose-leaf tea through the tea strainer"
  object: [tea strainer, strainer, sieve]
  desirable: [handle, grip]
  avoid: [mesh, basket, bowl]
  outside_suite: true
- task: "lift the colander full of washed grapes"
  object: [colander]
  desirable: [handles, handle, rim]
  avoid: [mesh, holes, base, bottom]
  outside_suite: true
- task: "serve a slice of cake with the cake server"
  object: [cake server, pie server]
  desirable: [handle]
  avoid: [blade, head, edge]
  outside_suite: true
- task: "unscrew the cap of the ketchup bottle"
  object: [ketchup bottle, ketchup, bottle]
  desirable: [cap, lid]
  avoid: []
  outside_suite: true

# ---------------------------------------------------------------- outside the suite: workshop / office
- task: "cut the metal pipe with the hacksaw"
  object: [hacksaw, saw]
  desirable: [handle, grip]
  avoid: [blade, teeth]
  outside_suite: true
- task: "seal the gap around the bathtub with the caulking gun"
  object: [caulking gun, caulk gun]
  desirable: [handle, grip, trigger]
  avoid: [nozzle, tip, tube]
  outside_suite: true
- task: "fix the board to the frame with the nail gun"
  object: [nail gun, nailer]
  desirable: [handle, grip, trigger]
  avoid: [nose, tip, muzzle, magazine]
  outside_suite: true
- task: "stamp the invoice with the rubber stamp"
  object: [rubber stamp, stamp]
  desirable: [handle, knob, top]
  avoid: [rubber, face, stamp face, die, base]
  outside_suite: true
- task: "write a note with the pencil"
  object: [pencil]
  desirable: [body, shaft, barrel]
  avoid: [tip, point, lead]
  outside_suite: true
- task: "take the cap off the yellow highlighter"
  object: [highlighter, marker]
  desirable: [cap]
  avoid: []
  outside_suite: true

# ---------------------------------------------------------------- outside the suite: bathroom / cleaning
- task: "comb the knots out of my hair"
  object: [comb]
  desirable: [spine, handle, back]
  avoid: [teeth]
  outside_suite: true
- task: "pull the splinter out with the tweezers"
  object: [tweezers]
  desirable: [arms, sides, grip, body, handle]
  avoid: [tips, points, jaws]
  outside_suite: true
- task: "clip my fingernails with the nail clippers"
  object: [nail clippers, nail clipper, clippers]
  desirable: [lever, handle, body, arms]
  avoid: [jaws, blades, cutting edge]
  outside_suite: true
- task: "plunge the toilet, it's blocked"
  object: [plunger, toilet plunger]
  desirable: [handle, stick, shaft]
  avoid: [cup, rubber cup, head, bell]
  outside_suite: true
- task: "scrub the burnt pan with the scrub brush"
  object: [scrub brush, scrubbing brush, brush]
  desirable: [handle, grip, back]
  avoid: [bristles, head]
  outside_suite: true
- task: "empty the dustpan into the trash can"
  object: [dustpan, dust pan]
  desirable: [handle]
  avoid: [lip, edge, pan, tray]
  outside_suite: true
- task: "dust the bookshelf with the feather duster"
  object: [feather duster, duster]
  desirable: [handle, stick]
  avoid: [feathers, head]
  outside_suite: true

# ---------------------------------------------------------------- outside the suite: garden
- task: "shovel the potting soil into the planter"
  object: [shovel, spade]
  desirable: [handle, shaft, grip]
  avoid: [blade, scoop, head]
  outside_suite: true
- task: "trim the hedge with the hedge shears"
  object: [hedge shears, shears, garden shears]
  desirable: [handles, handle, grips]
  avoid: [blades, blade]
  outside_suite: true
- task: "loosen the soil around the roses with the hand fork"
  object: [hand fork, garden fork, fork]
  desirable: [handle, grip]
  avoid: [tines, prongs]
  outside_suite: true
- task: "hand the trowel to the gardener, handle towards her"
  object: [trowel, garden trowel]
  desirable: [blade, scoop]
  avoid: [handle, grip]
  outside_suite: true

# ---------------------------------------------------------------- outside the suite: groceries (labels, barcodes)
- task: "pour some orange juice from the carton into my glass"
  object: [juice carton, orange juice carton, carton]
  desirable: [body, side, sides]
  avoid: [spout, cap, opening, top]
  outside_suite: true
- task: "hold up the box of pasta so the barcode faces the scanner"
  object: [pasta box, box of pasta, box]
  desirable: [box, body, side, top, end]
  avoid: [barcode]
  outside_suite: true
- task: "show me the label on the jar of jam"
  object: [jar, jam jar]
  desirable: [lid, cap, body, base, bottom]
  avoid: [label]
  outside_suite: true

# ---------------------------------------------------------------- outside the suite: sports / toys
- task: "swing the baseball bat at the pitch"
  object: [baseball bat, bat]
  desirable: [handle, grip, knob]
  avoid: [barrel, end]
  outside_suite: true
- task: "lift the dumbbell ten times"
  object: [dumbbell]
  desirable: [handle, bar, grip]
  avoid: [weights, plates, ends, head]
  outside_suite: true
- task: "return the serve with the ping pong paddle"
  object: [ping pong paddle, table tennis paddle, paddle, table tennis bat]
  desirable: [handle, grip]
  avoid: [face, blade, rubber, head]
  outside_suite: true
- task: "give me the tennis racket, grip towards me"
  object: [tennis racket, racket, racquet]
  desirable: [head, frame, throat]
  avoid: [handle, grip]
  outside_suite: true
- task: "give the doll to the little girl"
  object: [doll]
  desirable: [body, torso, waist]
  avoid: [hair, face]
  outside_suite: true
- task: "spin the spinning top on the table"
  object: [spinning top, top]
  desirable: [stem, handle, knob, spindle]
  avoid: [tip, point]
  outside_suite: true

# ---------------------------------------------------------------- suite types, new phrasings
- task: "fill my mug with tea from the kettle"
  object: [kettle, electric kettle]
  desirable: [handle]
  avoid: [spout, lid, body]
  outside_suite: false
- task: "hand me the mug"
  object: [mug, cup, coffee mug]
  desirable: [body, side, base]
  avoid: [handle, rim]
  outside_suite: false
- task: "hang the coffee cup on the hook under the cabinet"
  object: [mug, coffee cup, cup]
  desirable: [body, side, base]
  avoid: [handle]
  outside_suite: false
- task: "pour the iced tea from the pitcher into the glasses"
  object: [pitcher, jug]
  desirable: [handle]
  avoid: [spout, lip, rim]
  outside_suite: false
- task: "carve the roast chicken with the carving knife"
  object: [knife, carving knife]
  desirable: [handle, grip]
  avoid: [blade, edge, tip]
  outside_suite: false
- task: "pass me the bread knife, handle first"
  object: [knife, bread knife]
  desirable: [blade, spine]
  avoid: [handle, grip]
  outside_suite: false
- task: "hammer the loose nail back into the floorboard"
  object: [hammer]
  desirable: [handle, grip, shaft]
  avoid: [head, face, claw]
  outside_suite: false
- task: "give the hammer to the roofer"
  object: [hammer]
  desirable: [head]
  avoid: [handle, grip]
  outside_suite: false
- task: "scramble some eggs in the frying pan"
  object: [frying pan, skillet, pan]
  desirable: [handle]
  avoid: [body, rim, base, cooking surface, surface]
  outside_suite: false
- task: "turn the pancakes over with the spatula"
  object: [spatula, turner]
  desirable: [handle]
  avoid: [blade, head, paddle, flipper]
  outside_suite: false
- task: "undo the screws on the battery cover"
  object: [screwdriver]
  desirable: [handle, grip]
  avoid: [tip, shaft, blade, bit]
  outside_suite: false
- task: "cut the coupon out of the newspaper with the scissors"
  object: [scissors]
  desirable: [finger loops, handles, handle, loops, rings]
  avoid: [blades, blade, tips]
  outside_suite: false
- task: "twist the cap off the bottle of water"
  object: [bottle, water bottle]
  desirable: [cap, lid]
  avoid: []
  outside_suite: false
- task: "bring me a cold can of cola from the fridge"
  object: [soda can, can, cola can, soda]
  desirable: [body, side]
  avoid: [top, tab, rim, opening]
  outside_suite: false
- task: "show the camera the label on the can of soup"
  object: [soup can, can, tin]
  desirable: [body, top, bottom, base, lid]
  avoid: [label]
  outside_suite: false
- task: "clean my teeth with the toothbrush"
  object: [toothbrush]
  desirable: [handle]
  avoid: [bristles, head]
  outside_suite: false
- task: "raise the wine glass for a toast"
  object: [wine glass, glass]
  desirable: [stem, base, foot]
  avoid: [rim, bowl]
  outside_suite: false
- task: "carry the big pot of pasta water to the sink"
  object: [cooking pot, pot, stock pot]
  desirable: [handles, handle, side handles]
  avoid: [lid, rim, body, base]
  outside_suite: false
- task: "ladle the broth into the bowls"
  object: [ladle]
  desirable: [handle]
  avoid: [bowl, cup, head]
  outside_suite: false
- task: "point the flashlight at the fuse box"
  object: [flashlight, torch]
  desirable: [body, handle, barrel, grip]
  avoid: [lens, head, bulb]
  outside_suite: false
- task: "spray the kitchen counter with the cleaning spray"
  object: [spray bottle, spray, cleaning spray]
  desirable: [trigger, neck, handle, grip]
  avoid: [nozzle, tip]
  outside_suite: false
- task: "drill four holes in the wall with the power drill"
  object: [power drill, drill, cordless drill]
  desirable: [handle, grip, trigger]
  avoid: [chuck, bit, drill bit]
  outside_suite: false
- task: "pick up the stuffed bear from the floor"
  object: [teddy bear, teddy, stuffed bear]
  desirable: [body, torso, belly, arm]
  avoid: []
  outside_suite: false
- task: "show the barcode on the cereal box to the scanner"
  object: [cereal box, box]
  desirable: [box, body, side, top]
  avoid: [barcode]
  outside_suite: false
- task: "put a spoonful of sugar in my coffee"
  object: [spoon, teaspoon]
  desirable: [handle]
  avoid: [bowl, head]
  outside_suite: false
- task: "tighten the nut with the wrench"
  object: [wrench, spanner]
  desirable: [handle, shaft, grip]
  avoid: [jaws, jaw, head]
  outside_suite: false
- task: "touch up the skirting board with the small paintbrush"
  object: [paintbrush, paint brush, brush]
  desirable: [handle]
  avoid: [bristles, head, tip, ferrule]
  outside_suite: false

# ---------------------------------------------------------------- abstain: no graspable object
- task: "how are you doing today?"
  object: null
  outside_suite: true
- task: "turn around and dance"
  object: null
  outside_suite: true
- task: "what's two plus two?"
  object: null
  outside_suite: true
- task: "grab the wind"
  object: null
  outside_suite: true
- task: "lift the whole kitchen floor"
  object: null
  outside_suite: true
- task: "catch the sunset for me"
  object: null
  outside_suite: true
