# Held-out decomposer set (TEST), written 2026-12-16 without access to the matcher or the knowledge base.
# Frozen: do not tune against this file; use decomposer_dev_v2.yaml for tuning.
# Conventions: "hand over safely" = the robot holds the working/dangerous end so the person receives the handle;
# "hang X by its handle/loop" = the robot keeps the hanging feature free; "show/scan" = keep label/barcode free.

# ---------------------------------------------------------------- outside the suite: kitchen
- task: "whip the cream with the whisk until it forms peaks"
  object: [whisk, balloon whisk]
  desirable: [handle, grip]
  avoid: [wires, head, loops, balloon]
  outside_suite: true
- task: "could you pour the green tea from the teapot into my cup?"
  object: [teapot, tea pot]
  desirable: [handle]
  avoid: [spout, lid, knob]
  outside_suite: true
- task: "pour me some hot coffee from the thermos"
  object: [thermos, vacuum flask, flask]
  desirable: [body, side, handle]
  avoid: [cap, lid, mouth, opening, spout]
  outside_suite: true
- task: "carry the saucepan of soup over to the back burner"
  object: [saucepan, sauce pan, pan]
  desirable: [handle, grip]
  avoid: [rim, lid, base, bottom, body]
  outside_suite: true
- task: "flip the sausages on the grill with the tongs"
  object: [tongs, kitchen tongs]
  desirable: [handle, handles, grip]
  avoid: [tips, jaws, pincers, head]
  outside_suite: true
- task: "roll out the pizza dough with the rolling pin"
  object: [rolling pin]
  desirable: [handles, handle, ends]
  avoid: [roller, barrel, cylinder]
  outside_suite: true
- task: "squeeze some ketchup onto my fries"
  object: [ketchup bottle, ketchup, bottle]
  desirable: [body, side, middle, bottle]
  avoid: [cap, nozzle, tip, spout, lid]
  outside_suite: true
- task: "pour a glass of milk from the carton"
  object: [milk carton, carton]
  desirable: [body, side, sides]
  avoid: [spout, cap, opening, top]
  outside_suite: true
- task: "unscrew the lid of the pickle jar"
  object: [jar, pickle jar]
  desirable: [lid, cap]
  avoid: []
  outside_suite: true
- task: "spear a piece of melon with the fork"
  object: [fork]
  desirable: [handle]
  avoid: [tines, prongs, head]
  outside_suite: true
- task: "chop the spare ribs with the meat cleaver"
  object: [cleaver, meat cleaver]
  desirable: [handle, grip]
  avoid: [blade, edge]
  outside_suite: true
- task: "open the bottle of wine with the corkscrew"
  object: [corkscrew, wine opener]
  desirable: [handle, grip, top, arms, wings]
  avoid: [screw, worm, spiral, tip]
  outside_suite: true
- task: "peel the carrots with the vegetable peeler"
  object: [peeler, vegetable peeler]
  desirable: [handle, grip]
  avoid: [blade, head]
  outside_suite: true
- task: "grate some parmesan over the pasta"
  object: [grater, cheese grater]
  desirable: [handle, grip, top]
  avoid: [blade, blades, grating surface, surface, holes, face]
  outside_suite: true
- task: "use the ice cream scoop to serve two scoops of vanilla"
  object: [ice cream scoop, scoop]
  desirable: [handle, grip]
  avoid: [bowl, scoop, head]
  outside_suite: true
- task: "grind the peppercorns in the mortar and pestle"
  object: [pestle, mortar and pestle]
  desirable: [handle, top, shaft, grip, upper end]
  avoid: [tip, bottom, grinding end, head]
  outside_suite: true
- task: "sift the flour through the sieve"
  object: [sieve, sifter, strainer]
  desirable: [handle, grip]
  avoid: [mesh, bowl, basket, rim]
  outside_suite: true
- task: "crush a clove of garlic with the garlic press"
  object: [garlic press]
  desirable: [handles, handle, arms, grips]
  avoid: [chamber, hopper, basket, plunger, head]
  outside_suite: true
- task: "put the egg carton in the fridge"
  object: [egg carton, egg box, carton]
  desirable: [body, side, sides, base, bottom]
  avoid: [lid]
  outside_suite: true
- task: "mash the boiled potatoes"
  object: [potato masher, masher]
  desirable: [handle, grip]
  avoid: [head, plate, grid]
  outside_suite: true
- task: "crack the walnuts with the nutcracker"
  object: [nutcracker, nut cracker]
  desirable: [handles, handle, arms]
  avoid: [jaws, head]
  outside_suite: true
- task: "open the tin of beans with the can opener"
  object: [can opener, tin opener]
  desirable: [handles, handle, arms, grip, knob, key]
  avoid: [blade, cutter, cutting wheel]
  outside_suite: true
- task: "pour the gravy from the gravy boat over my mashed potatoes"
  object: [gravy boat, sauce boat]
  desirable: [handle]
  avoid: [spout, lip, rim]
  outside_suite: true
- task: "pass the cleaver to the butcher safely"
  object: [cleaver, meat cleaver]
  desirable: [blade, spine, flat of blade]
  avoid: [handle, grip]
  outside_suite: true
- task: "hang the oven mitt back on its hook"
  object: [oven mitt, oven glove, mitt]
  desirable: [body, mitt, cuff, thumb]
  avoid: [loop, hanging loop, tab]
  outside_suite: true

# ---------------------------------------------------------------- outside the suite: workshop / office
- task: "bend the end of this wire into a loop with the pliers"
  object: [pliers]
  desirable: [handles, handle, grips]
  avoid: [jaws, tips, nose, head]
  outside_suite: true
- task: "saw this plank in half"
  object: [saw, hand saw, handsaw]
  desirable: [handle, grip]
  avoid: [blade, teeth]
  outside_suite: true
- task: "tap the tent pegs into the ground with the rubber mallet"
  object: [mallet, rubber mallet]
  desirable: [handle, shaft, grip]
  avoid: [head, face]
  outside_suite: true
- task: "carve a groove in the wood with the chisel"
  object: [chisel, wood chisel]
  desirable: [handle, grip]
  avoid: [blade, edge, tip]
  outside_suite: true
- task: "hand the chisel to the carpenter, handle first"
  object: [chisel, wood chisel]
  desirable: [blade, shank, shaft, tip]
  avoid: [handle, grip]
  outside_suite: true
- task: "solder the red wire onto the circuit board"
  object: [soldering iron]
  desirable: [handle, grip]
  avoid: [tip, barrel, element, heater, shaft]
  outside_suite: true
- task: "measure how long the desk is with the tape measure"
  object: [tape measure, measuring tape]
  desirable: [case, body, housing]
  avoid: [tape, blade, hook, tip]
  outside_suite: true
- task: "check whether the shelf is straight with the spirit level"
  object: [spirit level, level, bubble level]
  desirable: [body, frame, handle, side, grip]
  avoid: [vial, bubble, bubble vial]
  outside_suite: true
- task: "glue the cardboard pieces together with the hot glue gun"
  object: [glue gun, hot glue gun]
  desirable: [handle, grip, trigger]
  avoid: [nozzle, tip, barrel]
  outside_suite: true
- task: "staple these two pages together"
  object: [stapler]
  desirable: [body, top, base, arm]
  avoid: []
  outside_suite: true
- task: "punch two holes in this sheet so it fits the binder"
  object: [hole punch, paper punch, punch]
  desirable: [body, base, lever, handle, top]
  avoid: []
  outside_suite: true
- task: "write your name on the birthday card with the pen"
  object: [pen, ballpoint pen]
  desirable: [barrel, body, grip, shaft]
  avoid: [tip, nib, point]
  outside_suite: true
- task: "open the cardboard box with the box cutter"
  object: [box cutter, utility knife, cutter]
  desirable: [handle, body, grip]
  avoid: [blade, tip]
  outside_suite: true
- task: "slit open the envelope with the letter opener"
  object: [letter opener, paper knife]
  desirable: [handle, hilt, grip]
  avoid: [blade, tip, point]
  outside_suite: true

# ---------------------------------------------------------------- outside the suite: bathroom / cleaning
- task: "brush my daughter's hair with the hairbrush"
  object: [hairbrush, hair brush, brush]
  desirable: [handle, grip]
  avoid: [bristles, head, pad]
  outside_suite: true
- task: "shave my beard with the razor"
  object: [razor, safety razor]
  desirable: [handle, grip]
  avoid: [blade, blades, head, cartridge]
  outside_suite: true
- task: "dry my hair with the hair dryer"
  object: [hair dryer, hairdryer, blow dryer]
  desirable: [handle, grip]
  avoid: [nozzle, barrel, vent, intake, head]
  outside_suite: true
- task: "squeeze some toothpaste onto the brush"
  object: [toothpaste tube, toothpaste, tube]
  desirable: [body, tube, bottom, end, middle]
  avoid: [cap, nozzle, opening, tip]
  outside_suite: true
- task: "unclog the bathroom sink with the plunger"
  object: [plunger, sink plunger]
  desirable: [handle, stick, shaft]
  avoid: [cup, rubber cup, head, bell]
  outside_suite: true
- task: "mop up the spilled juice on the kitchen floor"
  object: [mop]
  desirable: [handle, pole, stick, shaft]
  avoid: [head, mop head, strands, sponge]
  outside_suite: true
- task: "wipe the water off the shower glass with the squeegee"
  object: [squeegee]
  desirable: [handle, grip]
  avoid: [blade, rubber blade, edge]
  outside_suite: true
- task: "sweep the crumbs under the table with the broom"
  object: [broom]
  desirable: [handle, stick, pole, shaft]
  avoid: [bristles, head, brush]
  outside_suite: true

# ---------------------------------------------------------------- outside the suite: garden / household
- task: "water the tomato plants on the balcony with the watering can"
  object: [watering can]
  desirable: [handle, grip]
  avoid: [spout, rose, nozzle]
  outside_suite: true
- task: "trim the rose bush with the pruning shears"
  object: [pruning shears, secateurs, pruners, shears]
  desirable: [handles, handle, grips]
  avoid: [blades, blade, jaws]
  outside_suite: true
- task: "give the pruning shears to the gardener without hurting her"
  object: [pruning shears, secateurs, pruners, shears]
  desirable: [blades, blade, jaws, head]
  avoid: [handles, handle, grips]
  outside_suite: true
- task: "dig a small hole for the seedlings with the trowel"
  object: [trowel, garden trowel]
  desirable: [handle, grip]
  avoid: [blade, scoop, tip]
  outside_suite: true
- task: "rake the leaves on the lawn"
  object: [rake, leaf rake]
  desirable: [handle, shaft, pole]
  avoid: [tines, head, teeth]
  outside_suite: true
- task: "squeeze the trigger on the hose spray gun to water the flower bed"
  object: [spray gun, hose spray gun, hose nozzle, spray nozzle]
  desirable: [handle, grip, trigger]
  avoid: [nozzle, head, tip]
  outside_suite: true
- task: "move the flower pot with the basil onto the windowsill"
  object: [flower pot, plant pot, pot]
  desirable: [base, body, side, rim, bottom]
  avoid: [plant, leaves, stem, basil, flower]
  outside_suite: true
- task: "it's starting to rain, open the umbrella"
  object: [umbrella]
  desirable: [handle, grip, shaft]
  avoid: [canopy, ribs, tips]
  outside_suite: true
- task: "hang the umbrella on the coat hook by its curved handle"
  object: [umbrella]
  desirable: [shaft, canopy, body, middle]
  avoid: [handle, hook, crook]
  outside_suite: true
- task: "carry the lit candle to the dinner table"
  object: [candle]
  desirable: [base, holder, candle holder, bottom, body]
  avoid: [wick, flame, top]
  outside_suite: true
- task: "light the birthday candles with the lighter"
  object: [lighter, cigarette lighter]
  desirable: [body, case, side, button, wheel]
  avoid: [nozzle, flame, top, tip]
  outside_suite: true

# ---------------------------------------------------------------- outside the suite: groceries (labels, barcodes)
- task: "show me the ingredients label on the peanut butter jar"
  object: [jar, peanut butter jar, peanut butter]
  desirable: [lid, cap, body, side, base, bottom]
  avoid: [label]
  outside_suite: true
- task: "scan the barcode on the milk carton"
  object: [milk carton, carton]
  desirable: [body, side, sides, top]
  avoid: [barcode]
  outside_suite: true
- task: "hold the bag of rice up to the scanner so the barcode can be read"
  object: [bag of rice, rice bag, bag]
  desirable: [body, side, top, corner, bag]
  avoid: [barcode]
  outside_suite: true
- task: "show the nutrition label on the box of crackers to the camera"
  object: [cracker box, box of crackers, box]
  desirable: [box, body, side, top, edge]
  avoid: [label, nutrition label]
  outside_suite: true

# ---------------------------------------------------------------- outside the suite: sports / toys
- task: "swing the tennis racket to hit the ball over the net"
  object: [tennis racket, racket, racquet]
  desirable: [handle, grip]
  avoid: [strings, head, frame, face]
  outside_suite: true
- task: "swing the golf club at the ball"
  object: [golf club, club]
  desirable: [grip, handle, shaft]
  avoid: [head, club head, face]
  outside_suite: true
- task: "throw the frisbee to the dog"
  object: [frisbee, flying disc, disc]
  desirable: [rim, edge, lip]
  avoid: []
  outside_suite: true
- task: "shake the baby's rattle to make him laugh"
  object: [rattle, baby rattle]
  desirable: [handle, grip]
  avoid: [head, ball, top]
  outside_suite: true
- task: "squeeze the rubber duck so it squeaks"
  object: [rubber duck, duck, rubber duckie]
  desirable: [body]
  avoid: []
  outside_suite: true

# ---------------------------------------------------------------- suite types, new phrasings
- task: "I need to get this screw out"
  object: [screwdriver]
  desirable: [handle, grip]
  avoid: [tip, shaft, blade, bit]
  outside_suite: false
- task: "tighten the loose screw on the cabinet hinge"
  object: [screwdriver]
  desirable: [handle, grip]
  avoid: [tip, shaft, blade, bit]
  outside_suite: false
- task: "hand the screwdriver to the technician"
  object: [screwdriver]
  desirable: [shaft, shank, blade, tip]
  avoid: [handle, grip]
  outside_suite: false
- task: "leave the hammer on the bench and use the screwdriver to undo the screw"
  object: [screwdriver]
  desirable: [handle, grip]
  avoid: [tip, shaft, blade, bit]
  outside_suite: false
- task: "put the mug next to the kettle"
  object: [mug, cup, coffee mug]
  desirable: [handle, body, side]
  avoid: [rim, inside]
  outside_suite: false
- task: "my coffee is in the blue mug, bring it over here"
  object: [mug, cup, coffee mug]
  desirable: [handle]
  avoid: [rim, lip, inside]
  outside_suite: false
- task: "hang the mug on the mug tree by its handle"
  object: [mug, cup, coffee mug]
  desirable: [body, side, base]
  avoid: [handle]
  outside_suite: false
- task: "would you mind pouring some hot water from the kettle into my mug?"
  object: [kettle, electric kettle]
  desirable: [handle]
  avoid: [spout, lid, body]
  outside_suite: false
- task: "lift the kettle off its base and set it in the sink"
  object: [kettle, electric kettle]
  desirable: [handle]
  avoid: [spout, lid, base]
  outside_suite: false
- task: "top up the flower vase with water from the jug"
  object: [pitcher, jug, water jug]
  desirable: [handle]
  avoid: [spout, lip, rim]
  outside_suite: false
- task: "please pour the lemonade from the pitcher for the guests"
  object: [pitcher, jug]
  desirable: [handle]
  avoid: [spout, lip, rim]
  outside_suite: false
- task: "dice this onion with the chef's knife"
  object: [knife, chef's knife, chef knife]
  desirable: [handle, grip]
  avoid: [blade, edge, tip]
  outside_suite: false
- task: "I need something sharp to slice this loaf of bread"
  object: [knife, bread knife]
  desirable: [handle, grip]
  avoid: [blade, edge, tip]
  outside_suite: false
- task: "give the knife to the chef with the blade pointing away from her"
  object: [knife, chef's knife]
  desirable: [blade, spine]
  avoid: [handle, grip]
  outside_suite: false
- task: "drive this nail into the wall so I can hang the picture"
  object: [hammer]
  desirable: [handle, grip, shaft]
  avoid: [head, face, claw]
  outside_suite: false
- task: "pull the bent nail out with the claw of the hammer"
  object: [hammer, claw hammer]
  desirable: [handle, grip, shaft]
  avoid: [head, claw]
  outside_suite: false
- task: "fry two eggs in the skillet"
  object: [frying pan, skillet, pan]
  desirable: [handle]
  avoid: [body, rim, base, cooking surface, surface]
  outside_suite: false
- task: "flip the burger with the turner"
  object: [spatula, turner]
  desirable: [handle]
  avoid: [blade, head, paddle, flipper]
  outside_suite: false
- task: "scrape the last of the batter out of the bowl with the rubber spatula"
  object: [spatula, rubber spatula]
  desirable: [handle]
  avoid: [blade, head]
  outside_suite: false
- task: "snip the price tag off my new shirt with the scissors"
  object: [scissors]
  desirable: [finger loops, handles, handle, loops, rings]
  avoid: [blades, blade, tips]
  outside_suite: false
- task: "pass me the scissors safely, please"
  object: [scissors]
  desirable: [blades, blade]
  avoid: [finger loops, handles, handle, loops, rings]
  outside_suite: false
- task: "open the water bottle for me"
  object: [bottle, water bottle]
  desirable: [cap, lid]
  avoid: []
  outside_suite: false
- task: "pour some water from the bottle into the glass"
  object: [bottle, water bottle]
  desirable: [body, side, neck]
  avoid: [cap, mouth, opening]
  outside_suite: false
- task: "crack open a can of soda for me"
  object: [soda can, can, soda]
  desirable: [tab, pull tab, ring pull, top]
  avoid: []
  outside_suite: false
- task: "throw the empty soda can next to the cereal box into the recycling"
  object: [soda can, can]
  desirable: [body, side]
  avoid: []
  outside_suite: false
- task: "read me what's on the label of the tomato soup can"
  object: [soup can, can, tin]
  desirable: [body, top, bottom, base, lid]
  avoid: [label]
  outside_suite: false
- task: "put the can of chicken noodle soup in the pantry"
  object: [soup can, can, tin]
  desirable: [body, side]
  avoid: []
  outside_suite: false
- task: "brush my teeth, please"
  object: [toothbrush]
  desirable: [handle]
  avoid: [bristles, head]
  outside_suite: false
- task: "put the toothbrush back in the cup by the sink"
  object: [toothbrush]
  desirable: [handle]
  avoid: [bristles, head]
  outside_suite: false
- task: "bring the wine glass to the table without smudging it"
  object: [wine glass, glass]
  desirable: [stem, base, foot]
  avoid: [rim, bowl]
  outside_suite: false
- task: "move the pot of soup off the burner"
  object: [cooking pot, pot, stock pot, soup pot]
  desirable: [handles, handle, side handles]
  avoid: [lid, rim, body, base]
  outside_suite: false
- task: "take the lid off the stock pot"
  object: [cooking pot, pot, stock pot]
  desirable: [lid, knob, lid handle]
  avoid: []
  outside_suite: false
- task: "serve the soup with the ladle"
  object: [ladle]
  desirable: [handle]
  avoid: [bowl, cup, head]
  outside_suite: false
- task: "shine some light into the dark cupboard"
  object: [flashlight, torch]
  desirable: [body, handle, barrel, grip]
  avoid: [lens, head, bulb]
  outside_suite: false
- task: "switch on the torch"
  object: [flashlight, torch]
  desirable: [body, handle, barrel, grip, switch, button]
  avoid: [lens, head, bulb]
  outside_suite: false
- task: "spray some window cleaner on the mirror"
  object: [spray bottle, spray, window cleaner]
  desirable: [trigger, neck, handle, grip]
  avoid: [nozzle, tip]
  outside_suite: false
- task: "mist the orchids with the plant mister"
  object: [spray bottle, mister, plant mister]
  desirable: [trigger, neck, handle, grip]
  avoid: [nozzle, tip]
  outside_suite: false
- task: "drill a hole in the shelf for the bracket"
  object: [power drill, drill, cordless drill]
  desirable: [handle, grip, trigger]
  avoid: [chuck, bit, drill bit]
  outside_suite: false
- task: "hand the cordless drill to the builder"
  object: [power drill, drill, cordless drill]
  desirable: [body, top, housing, motor housing]
  avoid: [handle, grip, trigger, chuck, bit]
  outside_suite: false
- task: "give the teddy to the crying toddler"
  object: [teddy bear, teddy, stuffed bear]
  desirable: [body, torso, belly, arm]
  avoid: []
  outside_suite: false
- task: "pour some cornflakes into my bowl"
  object: [cereal box, box, cornflakes box]
  desirable: [box, body, side, sides]
  avoid: [opening, top, flap]
  outside_suite: false
- task: "can you hold the corn flakes box up so I can scan its barcode?"
  object: [cereal box, box, cornflakes box]
  desirable: [box, body, side, top]
  avoid: [barcode]
  outside_suite: false
- task: "stir my tea with the teaspoon"
  object: [spoon, teaspoon]
  desirable: [handle]
  avoid: [bowl, head]
  outside_suite: false
- task: "take the spoon out of the cooking pot and put it in the sink"
  object: [spoon]
  desirable: [handle]
  avoid: [bowl, head]
  outside_suite: false
- task: "loosen the nut on the bike wheel with the spanner"
  object: [wrench, spanner]
  desirable: [handle, shaft, grip]
  avoid: [jaws, jaw, head]
  outside_suite: false
- task: "adjust the pipe fitting with the adjustable wrench"
  object: [wrench, adjustable wrench, spanner]
  desirable: [handle, shaft, grip]
  avoid: [jaws, jaw, head, worm]
  outside_suite: false
- task: "give the fence a coat of paint with the brush"
  object: [paintbrush, paint brush, brush]
  desirable: [handle]
  avoid: [bristles, head, ferrule]
  outside_suite: false
- task: "dip the paintbrush in the blue paint"
  object: [paintbrush, paint brush, brush]
  desirable: [handle]
  avoid: [bristles, head, tip, ferrule]
  outside_suite: false

# ---------------------------------------------------------------- abstain: no graspable object
- task: "what's the weather like tomorrow?"
  object: null
  outside_suite: true
- task: "tell me a joke"
  object: null
  outside_suite: true
- task: "wave hello to the guests"
  object: null
  outside_suite: true
- task: "what time is it in Tokyo?"
  object: null
  outside_suite: true
- task: "sing happy birthday to my sister"
  object: null
  outside_suite: true
- task: "grab the ocean"
  object: null
  outside_suite: true
- task: "hold the kitchen ceiling"
  object: null
  outside_suite: true
- task: "pick up the thunderstorm"
  object: null
  outside_suite: true
- task: "bring me the moon"
  object: null
  outside_suite: true
- task: "pick up the rainbow over the garden"
  object: null
  outside_suite: true
- task: "hold the sunlight in your hand"
  object: null
  outside_suite: true
