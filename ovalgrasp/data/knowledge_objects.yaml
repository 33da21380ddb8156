# OVAL-Grasp knowledge base: household object types beyond the core 24 (schema: knowledge_base.yaml header)
objects:
  # ---------------------------------------------------------------- kitchen: vessels and cookware
  teapot:
    synonyms: [teapot, tea pot]
    description: a ceramic pot for brewing and serving tea with a loop handle on one side, a spout on the other and a lid
    shape: upright
    footprint_m: [0.16, 0.3]
    height_m: [0.1, 0.22]
    parts:
      handle: {kind: handle, synonyms: [handle, loop], rule: {protrusion: looped}}
      spout: {kind: spout, synonyms: [spout, snout], rule: {protrusion: largest}}
      knob: {kind: knob, synonyms: [knob, lid knob, finial], rule: {top: 0.08, inner: 0.3}}
      lid: {kind: lid, synonyms: [lid, cover, top], rule: {top: 0.2}}
      body: {kind: body, synonyms: [body, pot, belly], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [spout, lid], keywords: [brew, steep, infuse, tea leaves]}
  saucepan:
    synonyms: [saucepan, sauce pan, milk pan, sauce pot]
    description: a deep round metal cooking pan with one long straight handle and a lid, for sauces, milk and boiling
    shape: upright
    footprint_m: [0.25, 0.45]
    height_m: [0.07, 0.16]
    parts:
      handle: {kind: handle, synonyms: [handle, long handle, grip], rule: {protrusion: largest}}
      lid: {kind: lid, synonyms: [lid, cover], rule: {top: 0.22}}
      body: {kind: body, synonyms: [body, pan, side], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [lid, body], keywords: [simmer, sauce, heat, warm the milk]}
  wok:
    synonyms: [wok, stir-fry pan, chinese wok]
    description: a wide round-bottomed steel pan for stir-frying, with a long handle and sometimes a small helper handle
    shape: upright
    footprint_m: [0.4, 0.65]
    height_m: [0.08, 0.15]
    parts:
      handle: {kind: handle, synonyms: [handle, long handle, grip], rule: {protrusion: largest}}
      helper handle: {kind: handle, synonyms: [helper handle, side handle, loop], rule: {protrusion: smallest}}
      pan: {kind: body, synonyms: [pan, bowl, body, cooking surface], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [pan], keywords: [stir-fry, noodles, fried rice, toss the vegetables]}
  watering can:
    synonyms: [watering can, watering pot, sprinkling can]
    description: a garden can for watering plants with a long spout ending in a rose, a top handle and a water tank
    shape: upright
    footprint_m: [0.3, 0.6]
    height_m: [0.2, 0.4]
    parts:
      spout: {kind: spout, synonyms: [spout, rose, sprinkler head, nozzle], rule: {protrusion: farthest}}
      handle: {kind: handle, synonyms: [handle, top handle, grip], rule: {arch: 0.5}}
      body: {kind: body, synonyms: [body, tank, reservoir], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [spout], keywords: [sprinkle, water the garden, water the flowers, flower bed]}
  thermos:
    synonyms: [thermos, vacuum flask, flask, thermos flask, insulated bottle]
    description: a tall insulated vacuum flask that keeps drinks hot or cold, with a screw cap that doubles as a cup
    shape: upright
    footprint_m: [0.07, 0.13]
    height_m: [0.2, 0.35]
    parts:
      cap: {kind: cap, synonyms: [cap, cup, lid, stopper, top], rule: {narrow_end: 0.2}}
      base: {kind: base, synonyms: [base, bottom], rule: {bottom: 0.08}}
      body: {kind: body, synonyms: [body, flask, side], rule: core}
  travel mug:
    synonyms: [travel mug, travel cup, commuter mug, coffee tumbler]
    description: an insulated cylindrical mug for coffee on the go, with a sip lid on top and sometimes a side handle
    shape: upright
    footprint_m: [0.07, 0.14]
    height_m: [0.14, 0.22]
    parts:
      handle: {kind: handle, synonyms: [handle, grip], rule: {protrusion: looped}}
      lid: {kind: lid, synonyms: [lid, sip lid, top, mouthpiece], rule: {top: 0.16}}
      body: {kind: body, synonyms: [body, cup, sleeve], rule: core}
  drinking glass:
    synonyms: [drinking glass, tumbler, water glass, highball glass, juice glass, beer glass, pint glass]
    description: a plain cylindrical glass without a stem for drinking water, juice or beer
    shape: upright
    footprint_m: [0.06, 0.1]
    height_m: [0.08, 0.17]
    parts:
      rim: {kind: rim, synonyms: [rim, lip, edge, top], rule: {top: 0.1}}
      base: {kind: base, synonyms: [base, bottom], rule: {bottom: 0.1}}
      body: {kind: body, synonyms: [body, side, glass], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [rim], keywords: [juice, lemonade, glass of water, sip]}
  paper cup:
    synonyms: [paper cup, disposable cup, takeaway cup, plastic cup]
    description: a disposable paper or plastic cup for a takeaway drink, often with a snap-on plastic lid and a sleeve
    shape: upright
    footprint_m: [0.06, 0.11]
    height_m: [0.08, 0.17]
    parts:
      lid: {kind: lid, synonyms: [lid, plastic lid, top], rule: {top: 0.13}}
      rim: {kind: rim, synonyms: [rim, lip, edge], rule: {top: 0.2}}
      body: {kind: body, synonyms: [body, side, sleeve], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [lid, rim], keywords: [takeaway, latte, to go]}
  sippy cup:
    synonyms: [sippy cup, toddler cup, trainer cup, spill-proof cup]
    description: a spill-proof plastic cup for toddlers with a spouted lid and two side handles
    shape: upright
    footprint_m: [0.08, 0.15]
    height_m: [0.1, 0.17]
    parts:
      handles: {kind: handle, synonyms: [handles, side handles, grips], rule: {protrusion: all}}
      spout: {kind: spout, synonyms: [spout, mouthpiece, straw], rule: {top: 0.15}}
      lid: {kind: lid, synonyms: [lid, top], rule: {top: 0.25}}
      body: {kind: body, synonyms: [body, cup], rule: core}
  baby bottle:
    synonyms: [baby bottle, feeding bottle, nursing bottle]
    description: a small plastic bottle for feeding a baby milk, with a rubber teat held by a screw ring and a clear body
    shape: upright
    footprint_m: [0.05, 0.1]
    height_m: [0.12, 0.22]
    parts:
      teat: {kind: nozzle, synonyms: [teat, nipple, tip], rule: {top: 0.18}}
      cap: {kind: cap, synonyms: [cap, cover, screw ring, collar], rule: {narrow_end: 0.28}}
      body: {kind: body, synonyms: [body, bottle], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [teat], keywords: [feed, baby, formula, burp]}
  measuring cup:
    synonyms: [measuring cup, measuring jug, jug with markings]
    description: a clear cup or jug with volume markings, a pouring spout and a side handle, for measuring liquids
    shape: upright
    footprint_m: [0.1, 0.22]
    height_m: [0.07, 0.17]
    parts:
      handle: {kind: handle, synonyms: [handle, grip], rule: {protrusion: looped}}
      spout: {kind: spout, synonyms: [spout, lip], rule: {protrusion: largest}}
      body: {kind: body, synonyms: [body, cup, markings], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [spout], keywords: [millilitres, measure out, flour]}
  water jug:
    synonyms: [water jug, plastic jug, gallon jug, milk jug, water container, jerrycan, jerry can]
    description: a large plastic jug or container for water or milk with a carrying handle at the top and a screw cap
    shape: upright
    footprint_m: [0.15, 0.35]
    height_m: [0.2, 0.4]
    parts:
      cap: {kind: cap, synonyms: [cap, lid, spout cap], rule: {narrow_end: 0.08}}
      handle: {kind: handle, synonyms: [handle, grip, carry handle], rule: {top: 0.35}}
      body: {kind: body, synonyms: [body, side], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [cap], keywords: [gallon, refill the jug, water cooler]}
  filter jug:
    synonyms: [filter jug, water filter pitcher, brita jug, filter pitcher]
    description: a water-filtering jug with a hinged lid holding a filter cartridge, a side handle and a spout
    shape: upright
    footprint_m: [0.2, 0.3]
    height_m: [0.22, 0.3]
    parts:
      handle: {kind: handle, synonyms: [handle, grip], rule: {protrusion: looped}}
      spout: {kind: spout, synonyms: [spout, lip], rule: {protrusion: largest}}
      lid: {kind: lid, synonyms: [lid, flap, cover], rule: {top: 0.12}}
      body: {kind: body, synonyms: [body, reservoir], rule: core}
  creamer:
    synonyms: [creamer, cream jug, cream pitcher, milk creamer]
    description: a small jug with a lip and a little handle for serving milk or cream with coffee and tea
    shape: upright
    footprint_m: [0.07, 0.14]
    height_m: [0.06, 0.12]
    parts:
      handle: {kind: handle, synonyms: [handle, loop], rule: {protrusion: looped}}
      spout: {kind: spout, synonyms: [spout, lip], rule: {protrusion: largest}}
      body: {kind: body, synonyms: [body, belly], rule: core}
  gravy boat:
    synonyms: [gravy boat, sauce boat]
    description: a low boat-shaped serving jug for gravy or sauce with a long lip at one end and a handle at the other
    shape: upright
    footprint_m: [0.15, 0.25]
    height_m: [0.06, 0.12]
    parts:
      handle: {kind: handle, synonyms: [handle, loop], rule: {protrusion: looped}}
      spout: {kind: spout, synonyms: [spout, lip], rule: {protrusion: largest}}
      body: {kind: body, synonyms: [body, boat], rule: core}
  coffee pot:
    synonyms: [coffee pot, coffee carafe, percolator, coffee server]
    description: a tall pot or glass carafe for serving brewed coffee with a side handle, a pouring spout and a lid
    shape: upright
    footprint_m: [0.15, 0.25]
    height_m: [0.15, 0.28]
    parts:
      handle: {kind: handle, synonyms: [handle, grip], rule: {protrusion: looped}}
      spout: {kind: spout, synonyms: [spout, lip], rule: {protrusion: largest}}
      lid: {kind: lid, synonyms: [lid, top], rule: {top: 0.12}}
      body: {kind: body, synonyms: [body, carafe], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [spout, lid], keywords: [brew coffee, coffee, refill my cup]}
  french press:
    synonyms: [french press, cafetiere, coffee press, press pot]
    description: a glass coffee maker with a plunger rod through the lid, a mesh filter, a side handle and a spout
    shape: upright
    footprint_m: [0.12, 0.2]
    height_m: [0.18, 0.28]
    parts:
      handle: {kind: handle, synonyms: [handle, grip], rule: {protrusion: looped}}
      spout: {kind: spout, synonyms: [spout, lip], rule: {protrusion: largest}}
      plunger: {kind: knob, synonyms: [plunger, plunger knob, rod, knob], rule: {top: 0.12, inner: 0.45}}
      lid: {kind: lid, synonyms: [lid, top], rule: {top: 0.2}}
      body: {kind: body, synonyms: [body, beaker, glass], rule: core}
    tasks:
      plunge: {desirable: [plunger], undesirable: [spout], keywords: [plunge, push down, press down, plunger]}
  moka pot:
    synonyms: [moka pot, stovetop espresso maker, espresso pot, bialetti]
    description: an octagonal aluminium stovetop espresso maker with a bottom water chamber, a top pot with spout and a side handle
    shape: upright
    footprint_m: [0.12, 0.2]
    height_m: [0.14, 0.25]
    parts:
      handle: {kind: handle, synonyms: [handle, grip], rule: {protrusion: looped}}
      spout: {kind: spout, synonyms: [spout], rule: {protrusion: largest}}
      lid: {kind: lid, synonyms: [lid, top], rule: {top: 0.12}}
      base: {kind: base, synonyms: [base, boiler, bottom chamber], rule: {bottom: 0.42}}
      body: {kind: body, synonyms: [body, collector, top chamber], rule: core}
  decanter:
    synonyms: [decanter, wine decanter, whisky decanter]
    description: a glass vessel with a wide body and a narrow neck, closed by a glass stopper, for serving wine or spirits
    shape: upright
    footprint_m: [0.1, 0.25]
    height_m: [0.2, 0.35]
    parts:
      stopper: {kind: cap, synonyms: [stopper, cork, cap], rule: {narrow_end: 0.15}}
      neck: {kind: shaft, synonyms: [neck], rule: {band: [0.55, 0.85]}}
      body: {kind: body, synonyms: [body, bowl, base], rule: core}
    tasks:
      use: {desirable: [neck, body], undesirable: [stopper], keywords: [aerate, decant the wine, red wine]}
  cocktail shaker:
    synonyms: [cocktail shaker, boston shaker, drink shaker]
    description: a metal tumbler with a strainer top and a small cap for shaking cocktails with ice
    shape: upright
    footprint_m: [0.08, 0.12]
    height_m: [0.18, 0.28]
    parts:
      cap: {kind: cap, synonyms: [cap, top cap], rule: {narrow_end: 0.12}}
      strainer: {kind: lid, synonyms: [strainer, strainer top, lid], rule: {top: 0.35}}
      body: {kind: body, synonyms: [body, tin, cup], rule: core}
    tasks:
      use: {desirable: [body, strainer], undesirable: [cap], keywords: [cocktail, martini, shake the cocktail, strain]}
  bowl:
    synonyms: [bowl, soup bowl, cereal bowl, mixing bowl, salad bowl, rice bowl]
    description: a round open dish, deeper than a plate, for soup, cereal, salad or mixing, with a rim and a foot
    shape: upright
    footprint_m: [0.1, 0.32]
    height_m: [0.04, 0.14]
    parts:
      rim: {kind: rim, synonyms: [rim, edge, lip], rule: {top: 0.12}}
      base: {kind: base, synonyms: [base, foot, bottom], rule: {bottom: 0.08}}
      body: {kind: body, synonyms: [body, side, outside], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [rim], keywords: [cereal, salad, mixing, soup]}
  plate:
    synonyms: [plate, dinner plate, side plate, dish, serving plate]
    description: a flat round dish for serving and eating food, with a raised rim around a flat centre
    shape: upright
    footprint_m: [0.15, 0.32]
    height_m: [0.01, 0.04]
    parts:
      rim: {kind: rim, synonyms: [rim, edge, border], rule: {top: 0.5}}
      base: {kind: base, synonyms: [base, foot, bottom, underside], rule: {bottom: 0.15}}
      centre: {kind: body, synonyms: [centre, center, surface, middle, food area], rule: core}
    tasks:
      use: {desirable: [rim], undesirable: [centre], keywords: [dinner, food, main course, plate up]}
      move: {desirable: [rim], undesirable: [centre], keywords: [clear the table, put away, dishwasher, load]}
      handover: {desirable: [rim], undesirable: [centre]}
  saucer:
    synonyms: [saucer, tea saucer, coffee saucer]
    description: a small shallow plate that sits under a teacup with a ring in the middle
    shape: upright
    footprint_m: [0.12, 0.17]
    height_m: [0.01, 0.03]
    parts:
      rim: {kind: rim, synonyms: [rim, edge], rule: {top: 0.5}}
      well: {kind: body, synonyms: [well, centre, middle, surface], rule: core}
    tasks:
      use: {desirable: [rim], undesirable: [well], keywords: [under the cup, saucer, teacup saucer]}
  tray:
    synonyms: [tray, serving tray, tea tray, breakfast tray]
    description: a flat rectangular board with raised edges and handle cutouts at the ends for carrying dishes and drinks
    shape: box
    footprint_m: [0.35, 0.7]
    height_m: [0.02, 0.07]
    parts:
      handles: {kind: handle, synonyms: [handles, handle cutouts, handholds, ends], rule: {end: [taller, 0.12]}}
      edge: {kind: rim, synonyms: [edge, rim, lip, border], rule: {top: 0.5}}
      surface: {kind: body, synonyms: [surface, bed, bottom, centre], rule: core}
    tasks:
      use: {desirable: [handles], undesirable: [surface], keywords: [breakfast in bed, serve drinks, drinks]}
  baking tray:
    synonyms: [baking tray, baking sheet, cookie sheet, sheet pan, oven tray]
    description: a flat rectangular metal sheet with a low rim for baking cookies or roasting in the oven
    shape: box
    footprint_m: [0.35, 0.6]
    height_m: [0.01, 0.04]
    parts:
      rim: {kind: rim, synonyms: [rim, edge, lip], rule: {top: 0.6}}
      surface: {kind: body, synonyms: [surface, sheet, bottom], rule: core}
    tasks:
      use: {desirable: [rim], undesirable: [surface], keywords: [bake, oven, cookies, roast, slide, biscuits]}
  baking dish:
    synonyms: [baking dish, casserole dish, lasagna dish, roasting dish, gratin dish]
    description: a deep rectangular ceramic or glass oven dish with two side handles for lasagne, gratins and roasts
    shape: box
    footprint_m: [0.3, 0.5]
    height_m: [0.05, 0.1]
    parts:
      handles: {kind: handle, synonyms: [handles, side handles, ears, grips], rule: {end: [narrower, 0.1]}}
      rim: {kind: rim, synonyms: [rim, edge], rule: {top: 0.15}}
      body: {kind: body, synonyms: [body, dish, side], rule: core}
  pot lid:
    synonyms: [pot lid, pan lid, saucepan lid, glass lid]
    description: a round cover for a cooking pot or pan with a small knob handle at its centre
    shape: upright
    footprint_m: [0.16, 0.32]
    height_m: [0.02, 0.08]
    parts:
      knob: {kind: handle, synonyms: [knob, handle, grip], rule: {top: 0.4}}
      rim: {kind: rim, synonyms: [rim, edge], rule: {bottom: 0.15}}
      body: {kind: body, synonyms: [body, surface, dome], rule: core}
  jar:
    synonyms: [jar, glass jar, mason jar, storage jar, cookie jar, pickle jar]
    description: a wide-mouthed glass or plastic container with a screw lid for storing food
    shape: upright
    footprint_m: [0.06, 0.16]
    height_m: [0.07, 0.22]
    parts:
      lid: {kind: lid, synonyms: [lid, cap, top], rule: {top: 0.15}}
      body: {kind: body, synonyms: [body, side, glass], rule: core}
      label: {kind: label, synonyms: [label, sticker], rule: {texture: label}}
  food container:
    synonyms: [food container, tupperware, storage container, plastic container, lunch container]
    description: a plastic or glass box with a snap-on lid for storing leftovers or packed food
    shape: box
    footprint_m: [0.12, 0.3]
    height_m: [0.04, 0.12]
    parts:
      lid: {kind: lid, synonyms: [lid, cover, top, clips], rule: {top: 0.25}}
      body: {kind: body, synonyms: [body, box, tub], rule: core}
  lunch box:
    synonyms: [lunch box, lunchbox, bento box, lunch pail]
    description: a small box with a hinged lid and a carrying handle on top for taking a packed lunch to school or work
    shape: box
    footprint_m: [0.2, 0.32]
    height_m: [0.07, 0.16]
    parts:
      handle: {kind: handle, synonyms: [handle, carry handle], rule: {top: 0.25}}
      lid: {kind: lid, synonyms: [lid, cover, latch], rule: {top: 0.5}}
      body: {kind: body, synonyms: [body, box], rule: core}
  colander:
    synonyms: [colander, strainer, pasta strainer, pasta drainer]
    description: a perforated metal or plastic bowl with two side handles and a foot ring for draining pasta and rinsing food
    shape: upright
    footprint_m: [0.22, 0.38]
    height_m: [0.08, 0.16]
    parts:
      handles: {kind: handle, synonyms: [handles, side handles, grips, ears], rule: {protrusion: all}}
      base: {kind: base, synonyms: [base, foot, ring], rule: {bottom: 0.1}}
      bowl: {kind: body, synonyms: [bowl, basket, holes, body], rule: core}
    tasks:
      use: {desirable: [handles], undesirable: [bowl], keywords: [pasta, rinse, strain, vegetables]}
  sieve:
    synonyms: [sieve, mesh strainer, tea strainer, sifter, flour sieve]
    description: a round fine wire mesh basket on a long handle for sifting flour or straining tea and sauces
    shape: elongated
    footprint_m: [0.12, 0.4]
    height_m: [0.03, 0.1]
    parts:
      mesh: {kind: bowl, synonyms: [mesh, basket, screen, bowl], rule: {end: [wider, 0.45]}}
      handle: {kind: handle, synonyms: [handle, grip], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [mesh], keywords: [sift, flour, strain, dust with sugar]}
  funnel:
    synonyms: [funnel, kitchen funnel, oil funnel]
    description: a cone with a wide mouth narrowing to a thin tube for pouring liquids or powders into a small opening
    shape: upright
    footprint_m: [0.08, 0.2]
    height_m: [0.08, 0.2]
    parts:
      stem: {kind: nozzle, synonyms: [stem, tube, outlet, spout], rule: {top: 0.35}}
      rim: {kind: rim, synonyms: [rim, mouth, wide end], rule: {bottom: 0.1}}
      body: {kind: body, synonyms: [body, cone], rule: core}
  mortar:
    synonyms: [mortar, mortar and pestle, mortar bowl]
    description: a heavy stone or ceramic bowl in which spices and herbs are crushed with a pestle
    shape: upright
    footprint_m: [0.1, 0.2]
    height_m: [0.06, 0.14]
    parts:
      rim: {kind: rim, synonyms: [rim, lip, edge], rule: {top: 0.12}}
      base: {kind: base, synonyms: [base, foot], rule: {bottom: 0.15}}
      body: {kind: body, synonyms: [body, bowl, side], rule: core}
  pestle:
    synonyms: [pestle, grinding stick, muddler]
    description: a short heavy club-shaped stick with a rounded end for grinding spices in a mortar
    shape: elongated
    footprint_m: [0.1, 0.22]
    height_m: [0.03, 0.06]
    parts:
      head: {kind: head, synonyms: [head, grinding end, rounded end], rule: {end: [taller, 0.4]}}
      handle: {kind: handle, synonyms: [handle, grip, shaft], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [head], keywords: [grind, crush, spices, muddle]}
  salt shaker:
    synonyms: [salt shaker, pepper shaker, salt cellar, cruet]
    description: a small container with a perforated cap for sprinkling salt or pepper on food
    shape: upright
    footprint_m: [0.03, 0.07]
    height_m: [0.06, 0.12]
    parts:
      cap: {kind: cap, synonyms: [cap, top, holes, lid], rule: {narrow_end: 0.25}}
      body: {kind: body, synonyms: [body, side], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [cap], keywords: [sprinkle, season, salt, pepper]}
  pepper mill:
    synonyms: [pepper mill, pepper grinder, salt mill, salt grinder, spice grinder]
    description: a tall cylindrical mill that grinds peppercorns or salt when its top knob is twisted against the body
    shape: upright
    footprint_m: [0.04, 0.08]
    height_m: [0.12, 0.3]
    parts:
      knob: {kind: knob, synonyms: [knob, top, finial, crown], rule: {top: 0.12}}
      outlet: {kind: nozzle, synonyms: [outlet, bottom, grinder], rule: {bottom: 0.08}}
      body: {kind: body, synonyms: [body, barrel, side], rule: core}
    tasks:
      use: {desirable: [body, knob], undesirable: [outlet], keywords: [grind, crack, freshly ground, peppercorns]}
  spice jar:
    synonyms: [spice jar, spice bottle, seasoning jar, herb jar]
    description: a small glass or plastic jar of dried spice or herbs with a shaker insert and a screw cap
    shape: upright
    footprint_m: [0.04, 0.07]
    height_m: [0.07, 0.13]
    parts:
      cap: {kind: cap, synonyms: [cap, lid, top], rule: {narrow_end: 0.2}}
      body: {kind: body, synonyms: [body, side], rule: core}
      label: {kind: label, synonyms: [label, sticker], rule: {texture: label}}
  oil bottle:
    synonyms: [oil bottle, olive oil bottle, oil cruet, vinegar bottle, cooking oil]
    description: a glass or plastic bottle of cooking oil or vinegar with a pour spout or screw cap and a label
    shape: upright
    footprint_m: [0.06, 0.12]
    height_m: [0.2, 0.35]
    parts:
      cap: {kind: cap, synonyms: [cap, pourer, stopper, top], rule: {narrow_end: 0.1}}
      neck: {kind: shaft, synonyms: [neck], rule: {band: [0.62, 0.9]}}
      body: {kind: body, synonyms: [body, side], rule: core}
      label: {kind: label, synonyms: [label], rule: {texture: label}}
  toaster:
    synonyms: [toaster, pop-up toaster, bread toaster]
    description: an electric box appliance with slots on top for bread slices, a push-down lever and a browning dial
    shape: box
    footprint_m: [0.25, 0.42]
    height_m: [0.16, 0.24]
    parts:
      slots: {kind: rim, synonyms: [slots, slot, opening, top], rule: {top: 0.08}}
      lever: {kind: trigger, synonyms: [lever, handle, push-down lever], rule: {end: [narrower, 0.1]}}
      dial: {kind: knob, synonyms: [dial, knob, browning control], rule: {end: [narrower, 0.1]}}
      body: {kind: body, synonyms: [body, housing, side], rule: core}
    tasks:
      use: {desirable: [lever], undesirable: [slots], keywords: [toast, bread, push down, breakfast]}
      move: {desirable: [body], undesirable: [slots], keywords: [unplug, crumb tray, move the toaster]}
  kitchen scale:
    synonyms: [kitchen scale, weighing scale, digital scale, food scale]
    description: a flat electronic scale with a weighing platform, a small digital display and buttons for weighing ingredients
    shape: box
    footprint_m: [0.2, 0.32]
    height_m: [0.02, 0.05]
    parts:
      display: {kind: screen, synonyms: [display, screen, readout], rule: {end: [shorter, 0.15]}}
      buttons: {kind: trigger, synonyms: [buttons, tare button, power button], rule: {end: [shorter, 0.15]}}
      platform: {kind: body, synonyms: [platform, top, weighing plate, body], rule: core}
    tasks:
      use: {desirable: [platform], undesirable: [display], keywords: [weigh, grams, tare, kilograms]}
  kitchen timer:
    synonyms: [kitchen timer, egg timer, cooking timer]
    description: a small wind-up or digital timer with a turning dial or buttons that rings when cooking time is up
    shape: upright
    footprint_m: [0.05, 0.1]
    height_m: [0.04, 0.09]
    parts:
      dial: {kind: knob, synonyms: [dial, top, knob], rule: {top: 0.4}}
      body: {kind: body, synonyms: [body, base], rule: core}
    tasks:
      use: {desirable: [dial], undesirable: [], keywords: [timer, minutes, countdown, set the timer]}
  oven mitt:
    synonyms: [oven mitt, oven glove, pot holder, potholder]
    description: a thick padded fabric glove or pad for holding hot pans and trays, with a hanging loop at the cuff
    shape: elongated
    footprint_m: [0.2, 0.35]
    height_m: [0.02, 0.05]
    parts:
      cuff: {kind: rim, synonyms: [cuff, opening, wrist], rule: {end: [narrower, 0.3]}}
      loop: {kind: strap, synonyms: [loop, hanging loop, tag], rule: {end: [narrower, 0.1]}}
      body: {kind: body, synonyms: [body, mitt, pad], rule: core}
  egg carton:
    synonyms: [egg carton, egg box, carton of eggs, box of eggs]
    description: a moulded cardboard or plastic box with a hinged lid and cups holding a dozen or half dozen eggs
    shape: box
    footprint_m: [0.2, 0.35]
    height_m: [0.06, 0.08]
    parts:
      lid: {kind: lid, synonyms: [lid, top, flap], rule: {top: 0.5}}
      body: {kind: body, synonyms: [body, tray, cups], rule: core}
      label: {kind: label, synonyms: [label, print], rule: {texture: label}}
  # ---------------------------------------------------------------- kitchen: utensils and tools
  whisk:
    synonyms: [whisk, balloon whisk, egg whisk, wire whisk]
    description: a kitchen tool with a straight handle and a bulb of wire loops for beating eggs or whipping cream
    shape: elongated
    footprint_m: [0.2, 0.32]
    height_m: [0.04, 0.08]
    parts:
      wires: {kind: head, synonyms: [wires, wire loops, balloon, loops], rule: {end: [wider, 0.6]}}
      handle: {kind: handle, synonyms: [handle, grip], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [wires], keywords: [whisk, beat, whip, eggs, cream, batter]}
  cleaver:
    synonyms: [cleaver, meat cleaver, chopper, butcher knife]
    description: a heavy knife with a broad rectangular blade and a short handle for chopping meat and bones
    shape: elongated
    footprint_m: [0.25, 0.35]
    height_m: [0.01, 0.03]
    parts:
      handle: {kind: handle, synonyms: [handle, grip], rule: {end: [taller, 0.4]}}
      blade: {kind: blade, synonyms: [blade, edge, cutting edge, spine], rule: core}
  bread knife:
    synonyms: [bread knife, serrated knife, carving knife, slicing knife]
    description: a long knife with a serrated blade for slicing bread, cakes and roasts
    shape: elongated
    footprint_m: [0.3, 0.42]
    height_m: [0.01, 0.03]
    parts:
      handle: {kind: handle, synonyms: [handle, grip], rule: {end: [taller, 0.38]}}
      blade: {kind: blade, synonyms: [blade, edge, serrations, teeth], rule: core}
  paring knife:
    synonyms: [paring knife, vegetable knife, peeling knife, small knife, steak knife]
    description: a small knife with a short pointed blade for peeling, trimming and cutting fruit, vegetables or steak
    shape: elongated
    footprint_m: [0.15, 0.24]
    height_m: [0.01, 0.025]
    parts:
      handle: {kind: handle, synonyms: [handle, grip], rule: {end: [taller, 0.5]}}
      blade: {kind: blade, synonyms: [blade, edge, point], rule: core}
  pocket knife:
    synonyms: [pocket knife, penknife, swiss army knife, folding knife, jackknife, multitool]
    description: a small folding knife whose blades and tools fold into a handle that fits in a pocket
    shape: elongated
    footprint_m: [0.08, 0.22]
    height_m: [0.01, 0.03]
    parts:
      handle: {kind: handle, synonyms: [handle, body, scales, grip], rule: {end: [taller, 0.5]}}
      blade: {kind: blade, synonyms: [blade, edge, tools], rule: core}
  mallet:
    synonyms: [mallet, rubber mallet, wooden mallet, meat tenderizer, meat mallet]
    description: a hammer with a large rubber, wooden or textured head for striking without damage or for tenderising meat
    shape: elongated
    footprint_m: [0.2, 0.38]
    height_m: [0.04, 0.09]
    parts:
      head: {kind: head, synonyms: [head, face, striking face], rule: {end: [taller, 0.2]}}
      handle: {kind: handle, synonyms: [handle, grip, shaft], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [head], keywords: [tap, knock, tenderise, tenderize]}
  ice cream scoop:
    synonyms: [ice cream scoop, scooper, ice cream spoon, cookie scoop, disher]
    description: a kitchen utensil with a round metal scoop head, sometimes with a thumb release lever, on a short handle
    shape: elongated
    footprint_m: [0.17, 0.25]
    height_m: [0.03, 0.07]
    parts:
      scoop: {kind: bowl, synonyms: [scoop, bowl, head, cup], rule: {end: [wider, 0.3]}}
      lever: {kind: trigger, synonyms: [lever, thumb lever, release], rule: {top: 0.1}}  # a thin tab on top, when there is one
      handle: {kind: handle, synonyms: [handle, grip], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [scoop], keywords: [ice cream, dessert, sorbet, portion]}
  tongs:
    synonyms: [tongs, kitchen tongs, salad tongs, serving tongs, bbq tongs, grill tongs]
    description: a hinged utensil with two long arms ending in pincers for gripping and turning food
    shape: elongated
    footprint_m: [0.2, 0.42]
    height_m: [0.02, 0.06]
    parts:
      pincers: {kind: head, synonyms: [pincers, tips, ends, grippers, scallops], rule: {end: [bigger, 0.3]}}
      handle: {kind: handle, synonyms: [handle, arms, hinge end, grip], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [pincers], keywords: [grab, grill, barbecue, pick up food]}
  rolling pin:
    synonyms: [rolling pin, pastry roller, dough roller]
    description: a long wooden or marble cylinder, often with a handle at each end, for rolling out dough
    shape: elongated
    footprint_m: [0.3, 0.5]
    height_m: [0.04, 0.07]
    parts:
      roller: {kind: head, synonyms: [roller, barrel, cylinder, middle], rule: {section: thick}}
      handles: {kind: handle, synonyms: [handles, ends, grips], rule: core}
    tasks:
      use: {desirable: [handles], undesirable: [roller], keywords: [roll, dough, pastry, flatten]}
  grater:
    synonyms: [grater, box grater, cheese grater, vegetable grater]
    description: a metal tool with sharp perforated grating surfaces and a handle for shredding cheese and vegetables
    shape: upright
    footprint_m: [0.12, 0.3]
    height_m: [0.15, 0.26]
    parts:
      handle: {kind: handle, synonyms: [handle, top handle, grip], rule: {top: 0.18}}
      base: {kind: base, synonyms: [base, bottom, rim], rule: {bottom: 0.06}}
      grating surface: {kind: blade, synonyms: [grating surface, blades, holes, surface, teeth], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [grating surface], keywords: [grate, shred, cheese, zest, carrot]}
  peeler:
    synonyms: [peeler, vegetable peeler, potato peeler, y-peeler]
    description: a small hand tool with a slotted swivelling blade and a handle for peeling fruit and vegetables
    shape: elongated
    footprint_m: [0.14, 0.22]
    height_m: [0.01, 0.03]
    parts:
      handle: {kind: handle, synonyms: [handle, grip], rule: {end: [taller, 0.6]}}
      blade: {kind: blade, synonyms: [blade, edge, slot], rule: core}
  corkscrew:
    synonyms: [corkscrew, cork screw, wine opener, waiter's friend, wine key]
    description: a tool with a metal spiral worm and a handle or lever arms for pulling corks out of wine bottles
    shape: elongated
    footprint_m: [0.1, 0.2]
    height_m: [0.02, 0.07]
    parts:
      worm: {kind: tip, synonyms: [worm, spiral, screw, helix, point], rule: {end: [narrower, 0.45]}}
      handle: {kind: handle, synonyms: [handle, lever, arms, grip], rule: core}
    tasks:
      open: {desirable: [handle], undesirable: [worm], keywords: [cork, uncork the wine, wine]}
  bottle opener:
    synonyms: [bottle opener, beer opener, church key, cap lifter]
    description: a small flat metal tool with a hooked opening at one end for prying crown caps off bottles
    shape: elongated
    footprint_m: [0.08, 0.2]
    height_m: [0.003, 0.02]
    parts:
      opener: {kind: head, synonyms: [opener, hook, lip, opening, head], rule: {end: [wider, 0.35]}}
      handle: {kind: handle, synonyms: [handle, grip], rule: core}
    tasks:
      open: {desirable: [handle], undesirable: [opener], keywords: [beer, pop the cap, crown cap]}
  can opener:
    synonyms: [can opener, tin opener, manual can opener]
    description: a hand tool with two plier-like handles, a cutting wheel and a turning key for opening food tins
    shape: elongated
    footprint_m: [0.15, 0.24]
    height_m: [0.02, 0.05]
    parts:
      key: {kind: knob, synonyms: [key, turning key, crank, butterfly, knob], rule: {end: [taller, 0.25]}}
      cutting wheel: {kind: blade, synonyms: [cutting wheel, wheel, cutter, blade], rule: {end: [wider, 0.35]}}
      handles: {kind: handle, synonyms: [handles, arms, grips], rule: core}
    tasks:
      use: {desirable: [handles], undesirable: [cutting wheel], keywords: [crank, cut the lid, opener]}
      open: {desirable: [handles], undesirable: [cutting wheel], keywords: [can, tin, beans]}
  pizza cutter:
    synonyms: [pizza cutter, pizza wheel, rotary cutter, pastry wheel]
    description: a sharp rotating circular blade on a handle for slicing pizza or pastry
    shape: elongated
    footprint_m: [0.16, 0.25]
    height_m: [0.02, 0.1]
    parts:
      wheel: {kind: blade, synonyms: [wheel, blade, cutting wheel, disc], rule: {end: [wider, 0.4]}}
      handle: {kind: handle, synonyms: [handle, grip, guard, thumb guard, shank], rule: core}
  fork:
    synonyms: [fork, dinner fork, table fork, dessert fork, salad fork]
    description: an eating utensil with a handle and three or four pointed tines for spearing food
    shape: elongated
    footprint_m: [0.14, 0.22]
    height_m: [0.005, 0.03]
    parts:
      # the steel neck between grip and tines is the handle's, whatever its colour: the cut stays where it widens
      tines: {kind: tip, synonyms: [tines, prongs, points, head], rule: {end: [wider, 0.3], cut: width}}
      handle: {kind: handle, synonyms: [handle, grip], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [tines], keywords: [spear, stab, twirl, pasta]}
  carving fork:
    synonyms: [carving fork, meat fork, bbq fork, serving fork]
    description: a large two-pronged fork with a long handle for holding meat while carving or serving
    shape: elongated
    footprint_m: [0.25, 0.38]
    height_m: [0.01, 0.03]
    parts:
      handle: {kind: handle, synonyms: [handle, grip], rule: {end: [taller, 0.4]}}
      prongs: {kind: tip, synonyms: [prongs, tines, points], rule: core}
  chopsticks:
    synonyms: [chopsticks, pair of chopsticks, eating sticks]
    description: a pair of thin tapered sticks, held in one hand, for picking up food in East Asian cuisine
    shape: elongated
    footprint_m: [0.2, 0.28]
    height_m: [0.005, 0.02]
    parts:
      tips: {kind: tip, synonyms: [tips, points, thin ends, ends], rule: {end: [narrower, 0.35]}}
      handle: {kind: handle, synonyms: [handle, thick ends, top, upper part], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [tips], keywords: [noodles, sushi, rice, pick up food]}
  cutting board:
    synonyms: [cutting board, chopping board, breadboard, carving board]
    description: a flat rectangular wooden or plastic board, often with a handle hole, on which food is cut
    shape: box
    footprint_m: [0.3, 0.6]
    height_m: [0.01, 0.04]
    parts:
      handle: {kind: handle, synonyms: [handle, hole, handle hole, grip], rule: {end: [narrower, 0.15]}}
      board: {kind: body, synonyms: [board, surface, edge, body], rule: core}
    tasks:
      use: {desirable: [board], undesirable: [], keywords: [food prep, prepare, hold the board]}
  potato masher:
    synonyms: [potato masher, masher, vegetable masher]
    description: a kitchen tool with a flat perforated plate or wire zigzag at the end of a handle for mashing potatoes
    shape: elongated
    footprint_m: [0.22, 0.32]
    height_m: [0.04, 0.1]
    parts:
      plate: {kind: head, synonyms: [plate, masher plate, head, wire, grid], rule: {end: [taller, 0.25]}}
      handle: {kind: handle, synonyms: [handle, grip], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [plate], keywords: [mash, potatoes, puree, smash]}
  slotted spoon:
    synonyms: [slotted spoon, serving spoon, draining spoon, basting spoon, wooden spoon, mixing spoon]
    description: a large long-handled spoon, metal or wooden, sometimes with slots to drain liquid, for stirring and serving
    shape: elongated
    footprint_m: [0.25, 0.38]
    height_m: [0.01, 0.05]
    parts:
      bowl: {kind: bowl, synonyms: [bowl, head, slots, scoop], rule: {end: [wider, 0.33]}}
      handle: {kind: handle, synonyms: [handle, grip], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [bowl], keywords: [slotted, lift out, draining]}
  fish slice:
    synonyms: [fish slice, slotted turner, slotted spatula, fish spatula]
    description: a wide thin slotted turner with an angled head on a long handle for lifting and flipping delicate fish
    shape: elongated
    footprint_m: [0.25, 0.36]
    height_m: [0.01, 0.04]
    parts:
      handle: {kind: handle, synonyms: [handle, grip], rule: {end: [taller, 0.6]}}
      head: {kind: head, synonyms: [head, blade, slots], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [head], keywords: [fish, lift the fish, flip the fish]}
  pie server:
    synonyms: [pie server, cake server, cake slice, cake lifter, pie lifter]
    description: a flat triangular wedge-shaped blade on a handle for cutting and serving slices of cake or pie
    shape: elongated
    footprint_m: [0.22, 0.3]
    height_m: [0.01, 0.03]
    parts:
      handle: {kind: handle, synonyms: [handle, grip], rule: {end: [taller, 0.5]}}
      head: {kind: head, synonyms: [head, wedge, blade, edge], rule: core}
  skimmer:
    synonyms: [skimmer, spider strainer, wire skimmer, mesh skimmer, frying skimmer]
    description: a long-handled utensil with a flat wire mesh basket for lifting food out of hot oil or boiling water
    shape: elongated
    footprint_m: [0.3, 0.45]
    height_m: [0.02, 0.06]
    parts:
      basket: {kind: bowl, synonyms: [basket, mesh, head, web, bowl], rule: {end: [wider, 0.35]}}
      handle: {kind: handle, synonyms: [handle, grip], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [basket], keywords: [skim, dumplings, deep fry, oil]}
  baster:
    synonyms: [baster, turkey baster, bulb baster]
    description: a long tube with a rubber squeeze bulb at one end for sucking up and squirting juices over roasting meat
    shape: elongated
    footprint_m: [0.25, 0.35]
    height_m: [0.03, 0.06]
    parts:
      bulb: {kind: trigger, synonyms: [bulb, squeeze bulb, rubber bulb], rule: {end: [wider, 0.22]}}
      nozzle: {kind: nozzle, synonyms: [nozzle, tip, tube end], rule: {end: [narrower, 0.2]}}
      tube: {kind: body, synonyms: [tube, barrel, body], rule: core}
    tasks:
      use: {desirable: [tube, bulb], undesirable: [nozzle], keywords: [baste, turkey, juices, suck up]}
  garlic press:
    synonyms: [garlic press, garlic crusher, garlic squeezer]
    description: a hinged tool with a perforated chamber and plunger between two handles that squeezes garlic cloves through holes
    shape: elongated
    footprint_m: [0.15, 0.22]
    height_m: [0.02, 0.05]
    parts:
      chamber: {kind: head, synonyms: [chamber, basket, holes, head, plunger], rule: {end: [taller, 0.3]}}
      handles: {kind: handle, synonyms: [handles, arms, grips, levers], rule: core}
    tasks:
      use: {desirable: [handles], undesirable: [chamber], keywords: [crush, garlic, mince, cloves]}
      press: {desirable: [handles], undesirable: [chamber], keywords: [press the garlic, squeeze the handles, garlic press]}
  nutcracker:
    synonyms: [nutcracker, nut cracker]
    description: a hinged metal kitchen tool with two long handles and toothed jaws near the hinge for cracking nut shells
    shape: elongated
    footprint_m: [0.12, 0.22]
    height_m: [0.01, 0.04]
    parts:
      jaws: {kind: head, synonyms: [jaws, jaw, teeth, head, hinge], rule: {end: [wider, 0.3]}}
      handles: {kind: handle, synonyms: [handles, arms, grips, levers], rule: core}
    tasks:
      use: {desirable: [handles], undesirable: [jaws], keywords: [crack, nut, nuts, walnut, hazelnut, pecan, shell, lobster]}
  citrus juicer:
    synonyms: [citrus juicer, lemon squeezer, citrus press, reamer, juicer]
    description: a dish with a ribbed cone in the middle, a pouring lip and a handle for squeezing juice from citrus fruit
    shape: upright
    footprint_m: [0.12, 0.22]
    height_m: [0.06, 0.14]
    parts:
      handle: {kind: handle, synonyms: [handle, grip], rule: {protrusion: largest}}
      spout: {kind: spout, synonyms: [spout, lip], rule: {protrusion: largest}}
      cone: {kind: head, synonyms: [cone, reamer cone, ridges, dome], rule: {top: 0.5}}
      body: {kind: body, synonyms: [body, dish, bowl, base], rule: core}
    tasks:
      use: {desirable: [handle, body], undesirable: [cone], keywords: [juice, citrus, reamer, squeeze the juice]}
  measuring spoon:
    synonyms: [measuring spoon, measuring scoop]
    description: a small spoon with a round bowl of an exact volume and a flat handle, often ringed in a set
    shape: elongated
    footprint_m: [0.08, 0.16]
    height_m: [0.01, 0.03]
    parts:
      bowl: {kind: bowl, synonyms: [bowl, scoop, head], rule: {end: [taller, 0.4]}}
      handle: {kind: handle, synonyms: [handle, ring], rule: core}
  # ---------------------------------------------------------------- food packages and food
  milk carton:
    synonyms: [milk carton, carton of milk, juice carton, gable top carton, cream carton]
    description: a tall gable-topped cardboard carton of milk or juice with a plastic screw cap near the top
    shape: box
    footprint_m: [0.09, 0.14]
    height_m: [0.18, 0.28]
    parts:
      cap: {kind: cap, synonyms: [cap, spout, top, screw cap], rule: {bump: 0.5, top: 0.08}}
      gable: {kind: cover, synonyms: [gable, gable top, roof], rule: {top: 0.18}}
      body: {kind: body, synonyms: [body, side, carton], rule: core}
      label: {kind: label, synonyms: [label, print, brand], rule: {texture: label}}
      barcode: {kind: barcode, synonyms: [barcode, bar code], rule: {texture: barcode}}
  juice box:
    synonyms: [juice box, drink box, juice pack, drink pouch, capri sun]
    description: a small rectangular drink carton or pouch with a plastic straw stuck through a foil hole on top
    shape: box
    footprint_m: [0.06, 0.12]
    height_m: [0.08, 0.14]
    parts:
      straw: {kind: nozzle, synonyms: [straw, straw hole, hole], rule: {top: 0.3}}
      body: {kind: body, synonyms: [body, side, box], rule: core}
      label: {kind: label, synonyms: [label, print], rule: {texture: label}}
    tasks:
      use: {desirable: [body], undesirable: [straw], keywords: [straw, poke the straw, juice]}
  ketchup bottle:
    synonyms: [ketchup bottle, ketchup, sauce bottle, squeeze bottle, mayonnaise bottle, mayo]
    description: a plastic squeeze bottle of ketchup or sauce with a flip-top cap, often standing on it, and a label
    shape: upright
    footprint_m: [0.06, 0.11]
    height_m: [0.15, 0.25]
    parts:
      cap: {kind: cap, synonyms: [cap, flip top, lid, nozzle], rule: {narrow_end: 0.15}}
      body: {kind: body, synonyms: [body, side, bottle], rule: core}
      label: {kind: label, synonyms: [label, sticker], rule: {texture: label}}
    tasks:
      use: {desirable: [body], undesirable: [cap], keywords: [ketchup, fries, burger, squirt]}
  mustard bottle:
    synonyms: [mustard bottle, mustard, yellow mustard]
    description: a plastic squeeze bottle of yellow mustard with a pointed dispensing nozzle cap and a label
    shape: upright
    footprint_m: [0.06, 0.12]
    height_m: [0.15, 0.22]
    parts:
      nozzle: {kind: nozzle, synonyms: [nozzle, tip, spout, cap], rule: {top: 0.2}}
      body: {kind: body, synonyms: [body, side, bottle], rule: core}
      label: {kind: label, synonyms: [label, sticker], rule: {texture: label}}
    tasks:
      use: {desirable: [body], undesirable: [nozzle], keywords: [mustard, hot dog, pretzel, squirt]}
  jam jar:
    synonyms: [jam jar, jelly jar, jar of jam, honey jar, peanut butter jar, jar of honey]
    description: a glass or plastic jar of jam, honey or peanut butter with a screw-top metal lid and a label
    shape: upright
    footprint_m: [0.06, 0.12]
    height_m: [0.07, 0.15]
    parts:
      lid: {kind: lid, synonyms: [lid, cap, top], rule: {top: 0.15}}
      body: {kind: body, synonyms: [body, side, glass], rule: core}
      label: {kind: label, synonyms: [label, sticker], rule: {texture: label}}
  ring pull can:
    synonyms: [ring pull can, pull tab can, tuna can, can of tuna, sardine tin, cat food can, easy open can]
    description: a short food tin of tuna, fish or pet food with a ring-pull easy-open lid on top
    shape: upright
    footprint_m: [0.07, 0.12]
    height_m: [0.03, 0.08]
    parts:
      ring pull: {kind: tab, synonyms: [ring pull, pull ring, tab, ring], rule: {top: 0.06, inner: 0.75}}
      lid: {kind: lid, synonyms: [lid, top], rule: {top: 0.12}}
      body: {kind: body, synonyms: [body, side], rule: core}
      label: {kind: label, synonyms: [label, wrapper], rule: {texture: label}}
    tasks:
      open: {desirable: [ring pull], undesirable: [], keywords: [pull the ring, ring pull, tuna]}
  coffee can:
    synonyms: [coffee can, coffee tin, can of coffee, formula tin, master chef can]
    description: a large cylindrical can of ground coffee or milk powder with a plastic snap-on lid and a printed label
    shape: upright
    footprint_m: [0.1, 0.17]
    height_m: [0.12, 0.2]
    parts:
      lid: {kind: lid, synonyms: [lid, top, plastic lid], rule: {top: 0.12}}
      body: {kind: body, synonyms: [body, side], rule: core}
      label: {kind: label, synonyms: [label, wrapper], rule: {texture: label}}
  potted meat can:
    synonyms: [potted meat can, spam can, spam, luncheon meat tin, corned beef tin]
    description: a small rectangular rounded-corner tin of spam or potted meat with a ring pull or key on top
    shape: box
    footprint_m: [0.1, 0.14]
    height_m: [0.05, 0.09]
    parts:
      ring pull: {kind: tab, synonyms: [ring pull, key, tab], rule: {top: 0.08}}
      body: {kind: body, synonyms: [body, side, tin], rule: core}
      label: {kind: label, synonyms: [label, wrapper], rule: {texture: label}}
  cracker box:
    synonyms: [cracker box, box of crackers, cheez-it box, biscuit box, cookie box]
    description: a rectangular cardboard box of crackers or biscuits with a tuck-in top flap, a printed label and a barcode
    shape: box
    footprint_m: [0.16, 0.28]
    height_m: [0.15, 0.25]
    parts:
      flap: {kind: lid, synonyms: [flap, top flap, top, lid], rule: {top: 0.1}}
      body: {kind: body, synonyms: [body, side, box], rule: core}
      label: {kind: label, synonyms: [label, print, brand], rule: {texture: label}}
      barcode: {kind: barcode, synonyms: [barcode, bar code], rule: {texture: barcode}}
  sugar box:
    synonyms: [sugar box, box of sugar, sugar packet, sugar cubes, flour bag]
    description: a small rectangular cardboard box or paper packet of sugar or flour with a printed label and barcode
    shape: box
    footprint_m: [0.1, 0.2]
    height_m: [0.12, 0.2]
    parts:
      top: {kind: lid, synonyms: [top, flap, spout], rule: {top: 0.12}}
      body: {kind: body, synonyms: [body, side, box], rule: core}
      label: {kind: label, synonyms: [label, print], rule: {texture: label}}
      barcode: {kind: barcode, synonyms: [barcode, bar code], rule: {texture: barcode}}
  gelatin box:
    synonyms: [gelatin box, jello box, jell-o, pudding box, pudding mix]
    description: a small flat cardboard box of jelly or pudding mix with a printed label and a barcode
    shape: box
    footprint_m: [0.08, 0.13]
    height_m: [0.02, 0.1]
    parts:
      body: {kind: body, synonyms: [body, side, box], rule: core}
      label: {kind: label, synonyms: [label, print], rule: {texture: label}}
      barcode: {kind: barcode, synonyms: [barcode, bar code], rule: {texture: barcode}}
  chips tube:
    synonyms: [chips tube, chips can, pringles, pringles can, crisps tube, potato crisps tube]
    description: a tall cardboard tube of stacked potato crisps with a peelable foil seal under a plastic lid
    shape: upright
    footprint_m: [0.07, 0.1]
    height_m: [0.1, 0.26]
    parts:
      lid: {kind: lid, synonyms: [lid, plastic lid, top, foil seal], rule: {top: 0.06}}
      body: {kind: body, synonyms: [body, side, tube], rule: core}
      label: {kind: label, synonyms: [label, print], rule: {texture: label}}
  chips bag:
    synonyms: [chips bag, bag of chips, crisp packet, snack bag, bag of crisps]
    description: a sealed pillow-shaped foil plastic bag of potato chips or snacks with crimped ends and a printed label
    shape: box
    footprint_m: [0.2, 0.4]
    height_m: [0.04, 0.12]
    parts:
      seal: {kind: tab, synonyms: [seal, crimped end, top, tear notch], rule: {end: [shorter, 0.12]}}
      body: {kind: body, synonyms: [body, bag, side], rule: core}
      label: {kind: label, synonyms: [label, print, brand], rule: {texture: label}}
    tasks:
      use: {desirable: [body], undesirable: [], keywords: [snack, crisps, share]}
      open: {desirable: [seal], undesirable: [], keywords: [tear, rip, pull apart]}
  yogurt cup:
    synonyms: [yogurt cup, yoghurt cup, yogurt, yoghurt pot, pudding cup, dessert cup]
    description: a small plastic cup of yogurt or pudding sealed with a peel-off foil lid that has a tab
    shape: upright
    footprint_m: [0.06, 0.1]
    height_m: [0.05, 0.1]
    parts:
      lid: {kind: tab, synonyms: [lid, foil lid, foil, seal, tab], rule: {top: 0.08}}
      body: {kind: body, synonyms: [body, cup, side], rule: core}
      label: {kind: label, synonyms: [label, print], rule: {texture: label}}
    tasks:
      open: {desirable: [lid], undesirable: [], keywords: [peel the lid, foil, peel back]}
  apple:
    synonyms: [apple, red apple, green apple]
    description: a round crisp fruit with red or green skin and a short woody stem on top
    shape: upright
    footprint_m: [0.06, 0.1]
    height_m: [0.05, 0.09]
    parts:
      stem: {kind: tip, synonyms: [stem, stalk, top], rule: {top: 0.12, inner: 0.3}}
      body: {kind: body, synonyms: [body, skin, side, fruit], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [], keywords: [bite, crunch, fruit]}
      handover: {desirable: [body], undesirable: []}
  banana:
    synonyms: [banana, plantain]
    description: a long curved fruit with yellow skin and a stalk at one end that is pulled to peel it
    shape: elongated
    footprint_m: [0.15, 0.24]
    height_m: [0.03, 0.05]
    parts:
      stalk: {kind: tab, synonyms: [stalk, stem, top, end], rule: {end: [shorter, 0.15]}}
      body: {kind: body, synonyms: [body, peel, skin, middle], rule: core}
    tasks:
      peel: {desirable: [stalk], undesirable: [], keywords: [peel, unpeel, skin]}
      use: {desirable: [body], undesirable: [], keywords: [bite, snack, fruit]}
  orange:
    synonyms: [orange, tangerine, mandarin, clementine, grapefruit]
    description: a round citrus fruit with thick peelable orange skin and a small stem end at the top
    shape: upright
    footprint_m: [0.04, 0.12]
    height_m: [0.04, 0.11]
    parts:
      stem end: {kind: tip, synonyms: [stem end, stem, navel, top], rule: {top: 0.1, inner: 0.3}}
      body: {kind: body, synonyms: [body, skin, peel, fruit], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [], keywords: [segments, fruit, squeeze]}
      handover: {desirable: [body], undesirable: []}
  peach:
    synonyms: [peach, nectarine, plum, apricot]
    description: a round soft stone fruit with fuzzy or smooth red-yellow skin, a groove down one side and a stem end
    shape: upright
    footprint_m: [0.04, 0.09]
    height_m: [0.04, 0.08]
    parts:
      stem end: {kind: tip, synonyms: [stem end, stem, top], rule: {top: 0.1, inner: 0.3}}
      body: {kind: body, synonyms: [body, skin, fruit, flesh], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [], keywords: [bite, ripe, fruit]}
      handover: {desirable: [body], undesirable: []}
  lemon:
    synonyms: [lemon, lime]
    description: an oval yellow or green citrus fruit with pointed ends and a sour juice
    shape: upright
    footprint_m: [0.05, 0.09]
    height_m: [0.04, 0.07]
    parts:
      ends: {kind: tip, synonyms: [ends, tip, stem], rule: {protrusion: all}}
      body: {kind: body, synonyms: [body, skin, rind, peel], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [], keywords: [squeeze, zest, juice]}
      handover: {desirable: [body], undesirable: []}
  pear:
    synonyms: [pear, asian pear]
    description: a sweet fruit that is wide at the bottom and narrow at the top with a stem
    shape: upright
    footprint_m: [0.06, 0.1]
    height_m: [0.08, 0.13]
    parts:
      stem: {kind: tip, synonyms: [stem, stalk], rule: {top: 0.15, inner: 0.4}}
      neck: {kind: shaft, synonyms: [neck, top, narrow end], rule: {band: [0.55, 0.85]}}
      body: {kind: body, synonyms: [body, bottom, skin], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [], keywords: [bite, ripe, fruit]}
      handover: {desirable: [body], undesirable: []}
  # ---------------------------------------------------------------- cleaning
  cleaning brush:
    synonyms: [cleaning brush, brush, dish brush, bottle brush, washing-up brush, kitchen brush]
    description: a cleaning brush with stiff bristles at the end of a long handle for scrubbing dishes or bottles
    shape: elongated
    footprint_m: [0.2, 0.35]
    height_m: [0.03, 0.07]
    parts:
      bristles: {kind: bristles, synonyms: [bristles, brush head, head], rule: {end: [wider, 0.28]}}
      handle: {kind: handle, synonyms: [handle, grip], rule: core}
  scrub brush:
    synonyms: [scrub brush, scrubbing brush, nail brush, floor brush, hand brush]
    description: a handleless block brush with stiff bristles underneath and a wooden or plastic back held in the palm
    shape: box
    footprint_m: [0.1, 0.25]
    height_m: [0.04, 0.09]
    parts:
      bristles: {kind: bristles, synonyms: [bristles, underside, brush], rule: {bottom: 0.45}}
      back: {kind: handle, synonyms: [back, block, top, grip, handle], rule: core}
    tasks:
      use: {desirable: [back], undesirable: [bristles], keywords: [grout, stain, tiles, scrubbing]}
  wire brush:
    synonyms: [wire brush, steel brush, grill brush]
    description: a brush with stiff steel wire bristles on a wooden handle for removing rust, paint or grill residue
    shape: elongated
    footprint_m: [0.2, 0.4]
    height_m: [0.03, 0.06]
    parts:
      bristles: {kind: bristles, synonyms: [bristles, wires, head], rule: {end: [taller, 0.4]}}
      handle: {kind: handle, synonyms: [handle, grip], rule: core}
  dustpan:
    synonyms: [dustpan, dust pan, dustpan and brush]
    description: a flat scoop-shaped pan with a thin front lip and a short handle for collecting swept dirt
    shape: elongated
    footprint_m: [0.25, 0.4]
    height_m: [0.04, 0.1]
    parts:
      handle: {kind: handle, synonyms: [handle, grip], rule: {end: [narrower, 0.3]}}
      lip: {kind: rim, synonyms: [lip, edge, front edge, mouth], rule: {end: [wider, 0.12]}}
      pan: {kind: body, synonyms: [pan, scoop, tray, body], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [lip], keywords: [crumbs, dust, dirt, collect]}
  hand broom:
    synonyms: [hand broom, whisk broom, sweeping brush, short broom]
    description: a short broom with a row of long bristles and a small handle used with a dustpan
    shape: elongated
    footprint_m: [0.25, 0.4]
    height_m: [0.03, 0.08]
    parts:
      bristles: {kind: bristles, synonyms: [bristles, brush, head], rule: {end: [wider, 0.55]}}
      handle: {kind: handle, synonyms: [handle, grip], rule: core}
  broom:
    synonyms: [broom, push broom, floor broom, besom]
    description: a long pole with a wide head of bristles at one end for sweeping floors
    shape: elongated
    footprint_m: [1.0, 1.6]
    height_m: [0.04, 0.15]
    parts:
      bristles: {kind: bristles, synonyms: [bristles, head, brush], rule: {end: [wider, 0.22]}}
      handle: {kind: handle, synonyms: [handle, pole, stick, broomstick], rule: core}
  mop:
    synonyms: [mop, floor mop, swiffer, spin mop, flat mop]
    description: a long pole with a head of absorbent strings, sponge or microfibre pad for washing floors
    shape: elongated
    footprint_m: [1.0, 1.5]
    height_m: [0.04, 0.15]
    parts:
      head: {kind: head, synonyms: [head, mop head, strings, pad, sponge], rule: {end: [wider, 0.22]}}
      handle: {kind: handle, synonyms: [handle, pole, stick], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [head], keywords: [floor, spill, wet floor]}
  vacuum cleaner:
    synonyms: [vacuum cleaner, vacuum, hoover, hand vacuum, handheld vacuum, stick vacuum, dustbuster]
    description: an electric cleaner that sucks up dust and crumbs through a nozzle or floor head, held by the handle on its body or wand
    shape: elongated
    footprint_m: [0.3, 1.3]
    height_m: [0.08, 0.3]
    parts:
      head: {kind: nozzle, synonyms: [head, floor head, brush head, suction head, nozzle], rule: {end: [wider, 0.25]}}
      handle: {kind: handle, synonyms: [handle, grip, wand], rule: {end: [narrower, 0.3]}}
      body: {kind: body, synonyms: [body, canister, motor, dust bin, dust cup], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [head], keywords: [vacuum, hoover, suck up, carpet, rug, dust]}
  squeegee:
    synonyms: [squeegee, window squeegee, window wiper, shower squeegee]
    description: a tool with a flat rubber blade across a T-shaped head on a handle for wiping water off windows
    shape: elongated
    footprint_m: [0.25, 0.45]
    height_m: [0.02, 0.06]
    parts:
      rubber blade: {kind: head, synonyms: [rubber blade, blade, wiper, head, rubber], rule: {end: [wider, 0.35]}}
      handle: {kind: handle, synonyms: [handle, grip], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [rubber blade], keywords: [window, shower, streaks]}
  feather duster:
    synonyms: [feather duster, duster, dusting wand, microfibre duster]
    description: a handle topped with a fluffy head of feathers or microfibre for dusting shelves
    shape: elongated
    footprint_m: [0.3, 0.7]
    height_m: [0.04, 0.12]
    parts:
      feathers: {kind: bristles, synonyms: [feathers, head, fluff, microfibre], rule: {end: [wider, 0.55]}}
      handle: {kind: handle, synonyms: [handle, grip, stick], rule: core}
  lint roller:
    synonyms: [lint roller, sticky roller, clothes roller, fluff roller]
    description: a roll of sticky paper on a rotating holder with a handle for removing lint and pet hair from clothes
    shape: elongated
    footprint_m: [0.2, 0.3]
    height_m: [0.04, 0.07]
    parts:
      roller: {kind: head, synonyms: [roller, sticky roll, tape, head], rule: {end: [wider, 0.3]}}
      handle: {kind: handle, synonyms: [handle, grip], rule: core}
  sponge:
    synonyms: [sponge, kitchen sponge, scouring pad, dish sponge, bath sponge, loofah]
    description: a soft porous rectangular cleaning block, often with a rough green scouring layer on one side
    shape: box
    footprint_m: [0.08, 0.16]
    height_m: [0.02, 0.05]
    parts:
      scourer: {kind: head, synonyms: [scourer, scouring side, rough side, green side, pad], rule: {top: 0.3}}
      body: {kind: body, synonyms: [body, sponge, soft side, sides], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [scourer], keywords: [dishes, soak, soapy, wash up]}
  toilet brush:
    synonyms: [toilet brush, toilet bowl brush, loo brush, bog brush]
    description: a long-handled brush with a round head of stiff bristles for cleaning a toilet bowl
    shape: elongated
    footprint_m: [0.35, 0.5]
    height_m: [0.06, 0.11]
    parts:
      bristles: {kind: bristles, synonyms: [bristles, brush head, head], rule: {end: [wider, 0.25]}}
      handle: {kind: handle, synonyms: [handle, grip, stick], rule: core}
  plunger:
    synonyms: [plunger, toilet plunger, sink plunger, drain plunger]
    description: a rubber suction cup on the end of a wooden stick for unclogging toilets and drains
    shape: elongated
    footprint_m: [0.35, 0.6]
    height_m: [0.1, 0.16]
    parts:
      cup: {kind: head, synonyms: [cup, rubber cup, suction cup, head, bell], rule: {end: [wider, 0.22]}}
      handle: {kind: handle, synonyms: [handle, stick, shaft, pole], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [cup], keywords: [plunge, unclog, toilet, blockage]}
  bucket:
    synonyms: [bucket, pail, mop bucket, cleaning bucket, sand bucket]
    description: a round open container with a wire or plastic bail handle for carrying water, mop water or sand
    shape: upright
    footprint_m: [0.2, 0.4]
    height_m: [0.15, 0.35]
    parts:
      handle: {kind: handle, synonyms: [handle, bail, bail handle, wire handle], rule: {protrusion: largest}}
      rim: {kind: rim, synonyms: [rim, edge, top], rule: {top: 0.1}}
      body: {kind: body, synonyms: [body, side, pail], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [], keywords: [sand, mop water, pail]}
  trash can:
    synonyms: [trash can, waste bin, wastebasket, garbage can, rubbish bin, dustbin, pedal bin]
    description: a small bin with a lid, sometimes a pedal, for throwing away rubbish in a kitchen, office or bathroom
    shape: upright
    footprint_m: [0.2, 0.45]
    height_m: [0.25, 0.6]
    parts:
      lid: {kind: lid, synonyms: [lid, cover, top, flap], rule: {top: 0.12}}
      rim: {kind: rim, synonyms: [rim, edge, opening], rule: {top: 0.18}}
      body: {kind: body, synonyms: [body, side, bin], rule: core}
  bleach bottle:
    synonyms: [bleach bottle, bleach, bleach cleanser, detergent bottle, laundry detergent, cleaning bottle]
    description: a plastic bottle of bleach, cleanser or detergent with a child-proof screw cap, a grip and a warning label
    shape: upright
    footprint_m: [0.08, 0.18]
    height_m: [0.2, 0.32]
    parts:
      grip: {kind: handle, synonyms: [grip, handle, waist], rule: {protrusion: looped}}
      cap: {kind: cap, synonyms: [cap, lid, top, nozzle], rule: {narrow_end: 0.1}}
      body: {kind: body, synonyms: [body, side, bottle], rule: core}
      label: {kind: label, synonyms: [label, warning label], rule: {texture: label}}
    tasks:
      use: {desirable: [grip, body], undesirable: [cap], keywords: [bleach, disinfect, laundry, detergent]}
  dish soap:
    synonyms: [dish soap, dish soap bottle, dishwashing liquid, washing-up liquid, liquid soap bottle]
    description: a plastic bottle of washing-up liquid with a squeezable body and a push-pull or flip dispensing cap
    shape: upright
    footprint_m: [0.06, 0.12]
    height_m: [0.18, 0.3]
    parts:
      cap: {kind: cap, synonyms: [cap, flip cap, nozzle, top], rule: {narrow_end: 0.12}}
      body: {kind: body, synonyms: [body, side, bottle], rule: core}
      label: {kind: label, synonyms: [label], rule: {texture: label}}
    tasks:
      use: {desirable: [body], undesirable: [cap], keywords: [dishes, washing up, soap]}
  # ---------------------------------------------------------------- bathroom and personal care
  soap dispenser:
    synonyms: [soap dispenser, pump bottle, hand soap, soap pump, lotion pump]
    description: a bottle of liquid hand soap or lotion topped by a push-down pump head with a short spout
    shape: upright
    footprint_m: [0.06, 0.12]
    height_m: [0.15, 0.25]
    parts:
      nozzle: {kind: nozzle, synonyms: [nozzle, spout, outlet], rule: {protrusion: largest}}
      pump: {kind: trigger, synonyms: [pump, pump head, top, plunger], rule: {top: 0.2}}
      body: {kind: body, synonyms: [body, bottle, side], rule: core}
    tasks:
      use: {desirable: [pump], undesirable: [nozzle], keywords: [pump, dispense, wash hands, push down]}
      move: {desirable: [body], undesirable: [pump], keywords: [refill, top up the soap, soap bottle]}
  lotion bottle:
    synonyms: [lotion bottle, lotion, shampoo bottle, shampoo, conditioner, body wash, sunscreen]
    description: a plastic bottle of lotion, shampoo or sunscreen with a flip-top or screw cap and a printed label
    shape: upright
    footprint_m: [0.05, 0.11]
    height_m: [0.12, 0.25]
    parts:
      cap: {kind: cap, synonyms: [cap, flip top, lid, top], rule: {narrow_end: 0.12}}
      body: {kind: body, synonyms: [body, side, bottle], rule: core}
      label: {kind: label, synonyms: [label], rule: {texture: label}}
    tasks:
      use: {desirable: [body], undesirable: [cap], keywords: [apply, rub in, moisturise, moisturize]}
  toothpaste tube:
    synonyms: [toothpaste tube, toothpaste, tube of toothpaste, tube, ointment tube, cream tube]
    description: a soft squeezable plastic tube of toothpaste or cream with a screw or flip cap and a flat crimped end
    shape: elongated
    footprint_m: [0.1, 0.22]
    height_m: [0.02, 0.05]
    parts:
      cap: {kind: cap, synonyms: [cap, lid, top, nozzle], rule: {end: [narrower, 0.12]}}
      crimp: {kind: base, synonyms: [crimp, crimped end, flat end, bottom, seal], rule: {end: [wider, 0.12]}}
      body: {kind: body, synonyms: [body, tube, middle], rule: core}
    tasks:
      use: {desirable: [body, crimp], undesirable: [cap], keywords: [squeeze, toothpaste, teeth]}
  soap bar:
    synonyms: [soap bar, bar of soap, soap, hand soap bar]
    description: a smooth rectangular or oval bar of solid soap for washing hands
    shape: box
    footprint_m: [0.07, 0.12]
    height_m: [0.02, 0.04]
    parts:
      body: {kind: body, synonyms: [body, bar, side], rule: core}
      label: {kind: label, synonyms: [label, wrapper, logo], rule: {texture: label}}
  razor:
    synonyms: [razor, safety razor, shaving razor, disposable razor, cartridge razor]
    description: a shaving tool with a head holding thin sharp blades across the end of a long handle
    shape: elongated
    footprint_m: [0.1, 0.16]
    height_m: [0.02, 0.04]
    parts:
      head: {kind: blade, synonyms: [head, blades, blade, cartridge, edge], rule: {end: [wider, 0.2]}}
      handle: {kind: handle, synonyms: [handle, grip], rule: core}
  electric shaver:
    synonyms: [electric shaver, shaver, electric razor, beard trimmer, hair clippers]
    description: a handheld battery shaver or trimmer with a foil or rotary cutting head on top and an on switch
    shape: elongated
    footprint_m: [0.12, 0.2]
    height_m: [0.03, 0.06]
    parts:
      head: {kind: blade, synonyms: [head, foil, cutters, trimmer, blades], rule: {end: [wider, 0.25]}}
      switch: {kind: trigger, synonyms: [switch, button, power button], rule: {end: [wider, 0.35]}}
      body: {kind: handle, synonyms: [body, handle, grip, housing], rule: core}
  hairbrush:
    synonyms: [hairbrush, hair brush, paddle brush, round brush]
    description: a brush with rows of bristles or pins on a paddle or round head and a handle for brushing hair
    shape: elongated
    footprint_m: [0.18, 0.28]
    height_m: [0.03, 0.07]
    parts:
      bristles: {kind: bristles, synonyms: [bristles, pins, pad, cushion], rule: {top: 0.4}}  # standing above the paddle
      head: {kind: head, synonyms: [head, paddle, back], rule: {end: [wider, 0.5]}}
      handle: {kind: handle, synonyms: [handle, grip], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [bristles, head], keywords: [brush my hair, brush hair, tangles, hairstyle]}
      handover: {desirable: [head], undesirable: [handle, bristles]}  # held by the paddle's sides, not the pins
  comb:
    synonyms: [comb, hair comb, pocket comb, wide-tooth comb]
    description: a thin flat strip of plastic with a row of narrow teeth along a solid spine for combing hair
    shape: elongated
    footprint_m: [0.1, 0.22]
    height_m: [0.003, 0.01]
    parts:
      teeth: {kind: tip, synonyms: [teeth, tines, prongs], rule: {bottom: 0.55}}
      spine: {kind: handle, synonyms: [spine, back, handle, grip], rule: core}
    tasks:
      use: {desirable: [spine], undesirable: [teeth], keywords: [comb, hair, detangle, part]}
  hair dryer:
    synonyms: [hair dryer, hairdryer, blow dryer, hair drier]
    description: an electric pistol-shaped appliance that blows hot air from a nozzle, with a handle, switch and cord
    shape: elongated
    footprint_m: [0.22, 0.32]
    height_m: [0.08, 0.12]
    parts:
      nozzle: {kind: nozzle, synonyms: [nozzle, concentrator, barrel end, front], rule: {end: [narrower, 0.2]}}
      cord: {kind: strap, synonyms: [cord, cable, plug], rule: {end: [narrower, 0.2]}}
      handle: {kind: handle, synonyms: [handle, grip], rule: {bottom: 0.5}}
      switch: {kind: trigger, synonyms: [switch, button, control], rule: {bottom: 0.5}}
      body: {kind: body, synonyms: [body, housing, back, motor], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [nozzle], keywords: [dry, blow, hair, warm air]}
  nail clippers:
    synonyms: [nail clippers, toenail clippers, clippers, nail cutter]
    description: a small lever tool with curved cutting jaws at one end for trimming fingernails and toenails
    shape: elongated
    footprint_m: [0.05, 0.1]
    height_m: [0.01, 0.025]
    parts:
      jaws: {kind: blade, synonyms: [jaws, cutting edge, blades, edge], rule: {end: [shorter, 0.25]}}
      lever: {kind: trigger, synonyms: [lever, arm, top], rule: {top: 0.4}}
      body: {kind: body, synonyms: [body, base, bottom], rule: core}
    tasks:
      use: {desirable: [lever, body], undesirable: [jaws], keywords: [clip, nails, toenails, trim]}
  tweezers:
    synonyms: [tweezers, pair of tweezers, forceps]
    description: a small tool of two thin metal arms joined at one end, squeezed to pinch tiny objects or pluck hairs
    shape: elongated
    footprint_m: [0.08, 0.15]
    height_m: [0.005, 0.015]
    parts:
      tips: {kind: tip, synonyms: [tips, points, ends, jaws], rule: {end: [narrower, 0.3]}}
      arms: {kind: handle, synonyms: [arms, handle, grip, body], rule: core}
    tasks:
      use: {desirable: [arms], undesirable: [tips], keywords: [pluck, splinter, eyebrows, tweeze]}
  hand mirror:
    synonyms: [hand mirror, mirror, compact mirror, makeup mirror, vanity mirror]
    description: a small round or oval mirror in a frame with a handle or stand for checking one's face
    shape: elongated
    footprint_m: [0.1, 0.3]
    height_m: [0.01, 0.04]
    parts:
      handle: {kind: handle, synonyms: [handle, grip, stand], rule: {end: [narrower, 0.4]}}
      glass: {kind: screen, synonyms: [glass, mirror glass, reflective side, face], rule: {end: [wider, 0.6]}}
      frame: {kind: body, synonyms: [frame, back, edge], rule: core}
    tasks:
      use: {desirable: [handle, frame], undesirable: [glass], keywords: [reflect, makeup, face, mirror]}
  tissue box:
    synonyms: [tissue box, box of tissues, kleenex, facial tissues, tissues]
    description: a cardboard box of facial tissues with an oval opening in the top from which a tissue sticks out
    shape: box
    footprint_m: [0.12, 0.3]
    height_m: [0.08, 0.14]
    parts:
      tissue: {kind: tab, synonyms: [tissue, tissues, top tissue], rule: {top: 0.3}}
      opening: {kind: rim, synonyms: [opening, slot, hole, top], rule: {top: 0.36}}
      body: {kind: body, synonyms: [body, box, side], rule: core}
    tasks:
      use: {desirable: [tissue], undesirable: [], keywords: [pull a tissue, take a tissue, blow nose, tissue]}
      move: {desirable: [body], undesirable: [tissue], keywords: [box of tissues, tissue box, kleenex]}
  toilet paper:
    synonyms: [toilet paper, toilet roll, loo roll, paper towel roll, kitchen roll]
    description: a soft cylindrical roll of toilet paper or paper towel wound on a cardboard tube
    shape: upright
    footprint_m: [0.1, 0.17]
    height_m: [0.09, 0.28]
    parts:
      loose end: {kind: tab, synonyms: [loose end, end, sheet, flap], rule: {protrusion: largest}}
      tube: {kind: rim, synonyms: [tube, core, hole, cardboard tube], rule: {top: 0.1, inner: 0.4}}
      roll: {kind: body, synonyms: [roll, body, side, paper], rule: core}
    tasks:
      use: {desirable: [loose end], undesirable: [], keywords: [tear off, sheet, unroll]}
  pill bottle:
    synonyms: [pill bottle, medicine bottle, prescription bottle, vitamin bottle, pill container]
    description: a small plastic medicine bottle with a child-proof push-and-turn cap and a prescription label
    shape: upright
    footprint_m: [0.03, 0.07]
    height_m: [0.05, 0.12]
    parts:
      cap: {kind: cap, synonyms: [cap, lid, child-proof cap, top], rule: {narrow_end: 0.22}}
      body: {kind: body, synonyms: [body, side, bottle], rule: core}
      label: {kind: label, synonyms: [label, prescription], rule: {texture: label}}
  nail polish:
    synonyms: [nail polish, nail varnish, polish bottle]
    description: a small glass bottle of nail varnish closed by a tall cap with a brush attached underneath
    shape: upright
    footprint_m: [0.03, 0.06]
    height_m: [0.06, 0.11]
    parts:
      cap: {kind: cap, synonyms: [cap, lid, brush, top], rule: {narrow_end: 0.45}}
      body: {kind: body, synonyms: [body, bottle, glass], rule: core}
    tasks:
      use: {desirable: [cap], undesirable: [body], keywords: [paint nails, manicure, polish]}
  lipstick:
    synonyms: [lipstick, lip balm, chapstick, lip gloss]
    description: a small cylindrical tube of lipstick or lip balm with a pull-off cap and a twist-up base
    shape: elongated
    footprint_m: [0.06, 0.09]
    height_m: [0.015, 0.025]
    parts:
      cap: {kind: cap, synonyms: [cap, lid, top], rule: {end: [wider, 0.45]}}
      twist base: {kind: knob, synonyms: [twist base, base, bottom, dial], rule: {end: [narrower, 0.2]}}
      body: {kind: body, synonyms: [body, tube, case], rule: core}
    tasks:
      open: {desirable: [cap], undesirable: [], keywords: [take the cap off, remove the cap, uncap the lipstick]}
  deodorant:
    synonyms: [deodorant, deodorant stick, antiperspirant, roll-on]
    description: an oval plastic stick of solid deodorant with a pull-off cap and a twist wheel at the bottom
    shape: upright
    footprint_m: [0.04, 0.08]
    height_m: [0.1, 0.16]
    parts:
      cap: {kind: cap, synonyms: [cap, lid, top], rule: {narrow_end: 0.25}}
      wheel: {kind: knob, synonyms: [wheel, twist wheel, dial, bottom], rule: {bottom: 0.1}}
      body: {kind: body, synonyms: [body, side, stick], rule: core}
    tasks:
      open: {desirable: [cap], undesirable: [], keywords: [take the cap off, remove the cap, uncap the deodorant]}
  perfume bottle:
    synonyms: [perfume bottle, perfume, cologne, fragrance, eau de toilette]
    description: a small decorative glass bottle of perfume with a spray pump under a cap
    shape: upright
    footprint_m: [0.04, 0.1]
    height_m: [0.07, 0.15]
    parts:
      cap: {kind: cap, synonyms: [cap, lid, top], rule: {narrow_end: 0.3}}
      nozzle: {kind: nozzle, synonyms: [nozzle, atomiser, atomizer, sprayer, pump], rule: {top: 0.42}}
      body: {kind: body, synonyms: [body, bottle, glass], rule: core}
  aerosol can:
    synonyms: [aerosol can, spray can, aerosol, spray paint, hairspray, air freshener, shaving foam, deodorant spray, whipped cream can]
    description: a cylindrical pressurised metal can that sprays paint, foam or scent from a press-down nozzle under a cap
    shape: upright
    footprint_m: [0.05, 0.09]
    height_m: [0.12, 0.3]
    parts:
      cap: {kind: cap, synonyms: [cap, lid, top], rule: {narrow_end: 0.18}}
      nozzle: {kind: nozzle, synonyms: [nozzle, actuator, button, sprayer, valve], rule: {top: 0.22}}
      body: {kind: body, synonyms: [body, can, side], rule: core}
      label: {kind: label, synonyms: [label, print], rule: {texture: label}}
    tasks:
      use: {desirable: [body], undesirable: [nozzle], keywords: [shake, foam, freshen, spray paint]}
  # ---------------------------------------------------------------- workshop tools
  pliers:
    synonyms: [pliers, needle-nose pliers, combination pliers, long-nose pliers, slip-joint pliers, locking pliers]
    description: a hand tool with two hinged handles that close a pair of gripping jaws for holding and bending wire
    shape: elongated
    footprint_m: [0.12, 0.28]
    height_m: [0.01, 0.03]
    parts:
      jaws: {kind: head, synonyms: [jaws, nose, tips, gripping jaws], rule: {end: [narrower, 0.35]}}
      handles: {kind: handle, synonyms: [handles, grips, arms], rule: core}
    tasks:
      use: {desirable: [handles], undesirable: [jaws], keywords: [grip, bend, twist, wire]}
  wire cutters:
    synonyms: [wire cutters, side cutters, diagonal cutters, cable cutter, flush cutters]
    description: a plier-like hand tool with short sharp cutting jaws for snipping wire and cable
    shape: elongated
    footprint_m: [0.1, 0.22]
    height_m: [0.01, 0.025]
    parts:
      jaws: {kind: blade, synonyms: [jaws, cutting edges, blades, cutters], rule: {end: [narrower, 0.3]}}
      handles: {kind: handle, synonyms: [handles, grips, arms], rule: core}
    tasks:
      use: {desirable: [handles], undesirable: [jaws], keywords: [snip, wire, cable, strip]}
  hacksaw:
    synonyms: [hacksaw, coping saw, fret saw, bow saw, frame saw]
    description: a cutting tool with a thin toothed blade held taut in a metal frame with a pistol handle
    shape: elongated
    footprint_m: [0.3, 0.65]
    height_m: [0.02, 0.12]
    parts:
      handle: {kind: handle, synonyms: [handle, grip, pistol grip], rule: {end: [taller, 0.25]}}
      blade: {kind: blade, synonyms: [blade, teeth, cutting edge], rule: {bottom: 0.3}}
      frame: {kind: body, synonyms: [frame, bow, back], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [blade], keywords: [saw, metal, pipe, wood]}
  handsaw:  # a plain "saw" is this one: a frame saw is named as such
    synonyms: [handsaw, hand saw, saw, wood saw, panel saw, pruning saw]
    description: a saw with a wide flat toothed steel blade and a closed wooden or plastic handle for cutting wood
    shape: elongated
    footprint_m: [0.4, 0.7]
    height_m: [0.02, 0.06]
    parts:
      handle: {kind: handle, synonyms: [handle, grip, tote], rule: {end: [taller, 0.3]}}
      blade: {kind: blade, synonyms: [blade, teeth, cutting edge], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [blade], keywords: [saw, plank, branch, timber]}
  chisel:
    synonyms: [chisel, wood chisel, cold chisel, carving chisel]
    description: a tool with a flat sharpened steel blade on the end of a handle, struck with a mallet to carve wood
    shape: elongated
    footprint_m: [0.15, 0.35]
    height_m: [0.015, 0.04]
    parts:
      handle: {kind: handle, synonyms: [handle, grip], rule: {end: [taller, 0.45]}}
      blade: {kind: blade, synonyms: [blade, edge, cutting edge, bevel], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [blade], keywords: [carve, chisel, mortise, chip]}
  metal file:
    synonyms: [metal file, file, rasp, flat file, needle file, wood file]
    description: a hardened steel bar covered in rough cutting ridges with a handle, for smoothing metal or wood
    shape: elongated
    footprint_m: [0.15, 0.4]
    height_m: [0.01, 0.03]
    parts:
      handle: {kind: handle, synonyms: [handle, tang, grip], rule: {end: [taller, 0.3]}}
      file face: {kind: blade, synonyms: [file face, teeth, ridges, surface, blade], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [file face], keywords: [file, deburr, rasp, smooth the edge]}
  nail file:
    synonyms: [nail file, emery board, nail buffer]
    description: a thin flat stick with a rough abrasive surface for shaping and smoothing fingernails
    shape: elongated
    footprint_m: [0.1, 0.2]
    height_m: [0.002, 0.01]
    parts:
      handle: {kind: handle, synonyms: [handle, end, grip], rule: {end: [taller, 0.3]}}
      abrasive surface: {kind: blade, synonyms: [abrasive surface, surface, rough side, file], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [abrasive surface], keywords: [file, nails, manicure, shape the nails]}
  awl:
    synonyms: [awl, scratch awl, bradawl, ice pick, scriber]
    description: a pointed steel spike on a rounded handle for piercing holes in leather or wood and marking lines
    shape: elongated
    footprint_m: [0.12, 0.22]
    height_m: [0.02, 0.04]
    parts:
      handle: {kind: handle, synonyms: [handle, grip, knob], rule: {end: [taller, 0.55]}}
      point: {kind: tip, synonyms: [point, spike, tip, needle, shaft], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [point], keywords: [pierce, poke, leather, scribe]}
  utility knife:
    synonyms: [utility knife, stanley knife, craft knife, x-acto knife, hobby knife, retractable knife]
    description: a knife with a small replaceable sharp blade that retracts into a metal or plastic handle via a slider
    shape: elongated
    footprint_m: [0.12, 0.2]
    height_m: [0.01, 0.03]
    parts:
      blade: {kind: blade, synonyms: [blade, edge, tip], rule: {end: [shorter, 0.15]}}
      slider: {kind: trigger, synonyms: [slider, button, thumb slide, lock], rule: {top: 0.2}}
      handle: {kind: handle, synonyms: [handle, body, grip, housing], rule: core}
  box cutter:
    synonyms: [box cutter, snap-off knife, carton cutter, boxcutter, safety cutter]
    description: a slim plastic knife with a long snap-off segmented blade extended by a slider, for opening cardboard boxes
    shape: elongated
    footprint_m: [0.12, 0.2]
    height_m: [0.01, 0.03]
    parts:
      blade: {kind: blade, synonyms: [blade, edge, segment], rule: {end: [shorter, 0.2]}}
      slider: {kind: trigger, synonyms: [slider, button, thumb slide], rule: {top: 0.2}}
      handle: {kind: handle, synonyms: [handle, body, grip], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [blade], keywords: [open the box, cardboard, package, tape]}
  crowbar:
    synonyms: [crowbar, pry bar, wrecking bar, prybar, nail puller, flat bar]
    description: a steel bar with a flattened claw at one end and a curved hooked end for prying and pulling nails
    shape: elongated
    footprint_m: [0.3, 0.9]
    height_m: [0.02, 0.08]
    parts:
      hook: {kind: head, synonyms: [hook, curved end, gooseneck], rule: {end: [wider, 0.25]}}
      claw: {kind: tip, synonyms: [claw, flat end, blade, chisel end], rule: {end: [narrower, 0.12]}}
      bar: {kind: handle, synonyms: [bar, handle, shaft, middle], rule: core}
    tasks:
      use: {desirable: [bar], undesirable: [claw, hook], keywords: [pry, lever, pull nails, crate]}
  level:
    synonyms: [level, spirit level, bubble level, torpedo level]
    description: a long straight bar with glass bubble vials used to check that a surface is level or plumb
    shape: elongated
    footprint_m: [0.2, 1.2]
    height_m: [0.02, 0.07]
    parts:
      vial: {kind: screen, synonyms: [vial, bubble, window, glass], rule: {end: [wider, 0.15]}}
      body: {kind: body, synonyms: [body, bar, frame, edge], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [vial], keywords: [level, plumb, straight, bubble]}
  tape measure:
    synonyms: [tape measure, measuring tape, tape rule, retractable tape]
    description: a compact case holding a retractable steel measuring tape with a hook on its end and a lock button
    shape: box
    footprint_m: [0.06, 0.12]
    height_m: [0.03, 0.09]
    parts:
      hook: {kind: tip, synonyms: [hook, tab, end, tape end, blade], rule: {end: [narrower, 0.1]}}
      lock: {kind: trigger, synonyms: [lock, lock button, brake, button], rule: {top: 0.1}}
      case: {kind: body, synonyms: [case, housing, body, clip], rule: core}
    tasks:
      use: {desirable: [case], undesirable: [hook], keywords: [length, distance, width, extend]}
      handover: {desirable: [case], undesirable: [hook]}
  ruler:
    synonyms: [ruler, straightedge, scale ruler, meter stick, yardstick]
    description: a flat strip of plastic, wood or metal marked with length graduations for measuring and drawing straight lines
    shape: elongated
    footprint_m: [0.15, 1.0]
    height_m: [0.002, 0.01]
    parts:
      body: {kind: body, synonyms: [body, strip, edge, end], rule: core}
      markings: {kind: label, synonyms: [markings, scale, numbers, graduations], rule: {texture: label}}
    tasks:
      use: {desirable: [body], undesirable: [markings], keywords: [line, length, straight, underline]}
  caulking gun:
    synonyms: [caulking gun, caulk gun, sealant gun, silicone gun]
    description: a frame that holds a tube of sealant and pushes it out of the nozzle with a rod when the trigger is squeezed
    shape: elongated
    footprint_m: [0.3, 0.45]
    height_m: [0.06, 0.15]
    parts:
      nozzle: {kind: nozzle, synonyms: [nozzle, tip, tube tip, spout], rule: {end: [taller, 0.12]}}
      rod: {kind: shaft, synonyms: [rod, plunger, pusher], rule: {end: [shorter, 0.2]}}
      handle: {kind: handle, synonyms: [handle, grip, pistol grip], rule: {bottom: 0.55}}
      trigger: {kind: trigger, synonyms: [trigger, lever], rule: {bottom: 0.55}}
      frame: {kind: body, synonyms: [frame, cradle, barrel, tube, body], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [nozzle], keywords: [caulk, silicone, sealant, bead]}
  glue gun:
    synonyms: [glue gun, hot glue gun, hot melt gun]
    description: an electric pistol-shaped tool that melts glue sticks and pushes hot glue out of a metal nozzle by a trigger
    shape: elongated
    footprint_m: [0.15, 0.28]
    height_m: [0.03, 0.16]
    parts:
      nozzle: {kind: nozzle, synonyms: [nozzle, tip, metal tip], rule: {end: [narrower, 0.15]}}
      handle: {kind: handle, synonyms: [handle, grip, pistol grip], rule: {end: [wider, 0.5]}}
      trigger: {kind: trigger, synonyms: [trigger, feed trigger], rule: {end: [wider, 0.5]}}
      body: {kind: body, synonyms: [body, barrel, housing], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [nozzle], keywords: [glue, hot glue, craft, bond]}
  soldering iron:
    synonyms: [soldering iron, solder iron, soldering pen]
    description: an electric pen-like tool with a long heated metal tip on an insulated handle for melting solder
    shape: elongated
    footprint_m: [0.18, 0.3]
    height_m: [0.02, 0.04]
    parts:
      tip: {kind: tip, synonyms: [tip, bit, hot tip, point], rule: {end: [narrower, 0.15]}}
      handle: {kind: handle, synonyms: [handle, grip], rule: {end: [wider, 0.55]}}
      cord: {kind: strap, synonyms: [cord, cable, wire], rule: {end: [narrower, 0.15]}}
      barrel: {kind: shaft, synonyms: [barrel, heating element, shaft], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [tip, barrel], keywords: [solder, circuit, electronics, melt]}
      handover: {desirable: [handle], undesirable: [tip, barrel]}
  multimeter:
    synonyms: [multimeter, voltmeter, voltage tester, meter]
    description: a handheld electronic meter with a display, a rotary selector dial and test probes for measuring voltage and current
    shape: box
    footprint_m: [0.14, 0.22]
    height_m: [0.03, 0.06]
    parts:
      probes: {kind: tip, synonyms: [probes, leads, test leads, tips], rule: {end: [narrower, 0.15]}}
      display: {kind: screen, synonyms: [display, screen, readout], rule: {end: [wider, 0.3]}}
      dial: {kind: knob, synonyms: [dial, selector, knob, switch], rule: {top: 0.2}}
      body: {kind: body, synonyms: [body, case, housing], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [probes, display], keywords: [voltage, current, test, circuit]}
      handover: {desirable: [body], undesirable: [probes]}
  paint roller:
    synonyms: [paint roller, roller brush, paint roller frame, foam roller]
    description: a cylindrical paint-absorbing roller cover on a bent wire frame with a handle, for painting walls
    shape: elongated
    footprint_m: [0.25, 0.45]
    height_m: [0.04, 0.12]
    parts:
      roller: {kind: head, synonyms: [roller, roller cover, sleeve, nap], rule: {end: [taller, 0.5]}}
      handle: {kind: handle, synonyms: [handle, grip], rule: {end: [shorter, 0.3]}}
      frame: {kind: shaft, synonyms: [frame, wire frame, arm, cage], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [roller], keywords: [roll, wall, ceiling, coat]}
  paint can:
    synonyms: [paint can, paint tin, can of paint, paint bucket, paint pot]
    description: a round metal or plastic can of paint with a pry-off lid, a wire bail handle and a label
    shape: upright
    footprint_m: [0.12, 0.3]
    height_m: [0.1, 0.3]
    parts:
      handle: {kind: handle, synonyms: [handle, bail, wire handle], rule: {protrusion: largest}}
      lid: {kind: lid, synonyms: [lid, top, cover], rule: {top: 0.06}}
      body: {kind: body, synonyms: [body, side], rule: core}
      label: {kind: label, synonyms: [label, colour swatch], rule: {texture: label}}
    tasks:
      use: {desirable: [handle], undesirable: [lid], keywords: [dip, paint tin, can of paint]}
  putty knife:
    synonyms: [putty knife, scraper, paint scraper, filling knife, spackle knife, joint knife]
    description: a tool with a flat flexible steel blade with a blunt square edge on a handle for spreading filler or scraping paint
    shape: elongated
    footprint_m: [0.18, 0.3]
    height_m: [0.01, 0.03]
    parts:
      handle: {kind: handle, synonyms: [handle, grip], rule: {end: [taller, 0.5]}}
      blade: {kind: blade, synonyms: [blade, edge, spreader], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [blade], keywords: [scrape, filler, putty, spackle]}
  trowel:
    synonyms: [trowel, masonry trowel, plastering trowel, brick trowel, pointing trowel]
    description: a flat pointed or rectangular steel blade joined by a raised shank to a handle, for spreading mortar or plaster
    shape: elongated
    footprint_m: [0.2, 0.4]
    height_m: [0.05, 0.1]
    parts:
      handle: {kind: handle, synonyms: [handle, grip], rule: {end: [taller, 0.4]}}
      blade: {kind: head, synonyms: [blade, plate, face, point], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [blade], keywords: [mortar, plaster, brick, cement]}
  allen key:
    synonyms: [allen key, hex key, allen wrench, hex wrench]
    description: an L-shaped bar of hexagonal steel whose short arm is inserted into a hex socket screw and turned by the long arm
    shape: elongated
    footprint_m: [0.05, 0.2]
    height_m: [0.005, 0.05]
    parts:
      short arm: {kind: tip, synonyms: [short arm, tip, end, hex end], rule: {end: [wider, 0.15]}}
      long arm: {kind: handle, synonyms: [long arm, handle, grip], rule: core}
    tasks:
      use: {desirable: [long arm], undesirable: [short arm], keywords: [hex, flat-pack, furniture, assemble]}
  ratchet:
    synonyms: [ratchet, socket wrench, ratchet wrench, socket set]
    description: a wrench with a ratcheting head that holds a socket, a small direction lever and a long handle
    shape: elongated
    footprint_m: [0.15, 0.35]
    height_m: [0.02, 0.06]
    parts:
      head: {kind: head, synonyms: [head, socket, drive], rule: {end: [wider, 0.22]}}
      lever: {kind: trigger, synonyms: [lever, switch, direction lever], rule: {end: [wider, 0.3]}}
      handle: {kind: handle, synonyms: [handle, grip], rule: core}
  clamp:
    synonyms: [clamp, c-clamp, g-clamp, bar clamp, quick clamp, spring clamp]
    description: a tool with two jaws closed by a screw or squeeze handle for holding workpieces together
    shape: elongated
    footprint_m: [0.1, 0.45]
    height_m: [0.02, 0.1]
    parts:
      jaws: {kind: head, synonyms: [jaws, pads, jaw], rule: {end: [wider, 0.3]}}
      handle: {kind: handle, synonyms: [handle, grip, trigger handle], rule: {end: [narrower, 0.3]}}
      screw: {kind: knob, synonyms: [screw, spindle, tommy bar, knob], rule: {end: [narrower, 0.3]}}
      frame: {kind: body, synonyms: [frame, bar, body], rule: core}
    tasks:
      use: {desirable: [handle, frame], undesirable: [jaws], keywords: [clamp, secure, glue up, hold together]}
  staple gun:
    synonyms: [staple gun, tacker, stapling gun, upholstery stapler]
    description: a heavy-duty hand stapler with a long squeeze lever on top for driving staples into wood
    shape: elongated
    footprint_m: [0.15, 0.3]
    height_m: [0.04, 0.12]
    parts:
      nose: {kind: tip, synonyms: [nose, head, front, staple outlet], rule: {end: [taller, 0.25]}}
      lever: {kind: trigger, synonyms: [lever, handle lever, trigger], rule: {top: 0.35}}
      body: {kind: body, synonyms: [body, magazine, base, grip], rule: core}
    tasks:
      use: {desirable: [lever, body], undesirable: [nose], keywords: [staple, upholstery, tack, fasten]}
  nail gun:
    synonyms: [nail gun, nailer, brad nailer, framing nailer, finish nailer, nailgun]
    description: a pistol-shaped power tool that fires nails into wood from a magazine when its nose is pressed and the trigger pulled
    shape: elongated
    footprint_m: [0.25, 0.45]
    height_m: [0.1, 0.3]
    parts:
      nose: {kind: tip, synonyms: [nose, muzzle, tip, safety tip, front], rule: {end: [narrower, 0.15]}}
      magazine: {kind: shaft, synonyms: [magazine, nail strip, clip], rule: {bottom: 0.3}}
      trigger: {kind: trigger, synonyms: [trigger], rule: {bottom: 0.55}}
      handle: {kind: handle, synonyms: [handle, grip, pistol grip], rule: {end: [wider, 0.45]}}
      body: {kind: body, synonyms: [body, housing, motor], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [nose], keywords: [framing, brads, fasten, skirting board, fire a nail]}
      handover: {desirable: [body], undesirable: [handle, nose]}
  axe:
    synonyms: [axe, ax, hatchet, splitting axe, tomahawk]
    description: a chopping tool with a heavy wedge-shaped steel head and sharp edge on a long wooden handle
    shape: elongated
    footprint_m: [0.3, 0.9]
    height_m: [0.03, 0.18]
    parts:
      head: {kind: blade, synonyms: [head, blade, bit, edge], rule: {end: [wider, 0.18]}}
      handle: {kind: handle, synonyms: [handle, haft, helve, grip], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [head], keywords: [split, log, kindling, firewood]}
  sledgehammer:
    synonyms: [sledgehammer, sledge hammer, sledge, club hammer, lump hammer]
    description: a heavy hammer with a large flat steel head on a long handle for demolition or driving stakes
    shape: elongated
    footprint_m: [0.25, 0.9]
    height_m: [0.06, 0.14]
    parts:
      head: {kind: head, synonyms: [head, face, striking face], rule: {end: [taller, 0.15]}}
      handle: {kind: handle, synonyms: [handle, haft, grip], rule: core}
  toolbox:
    synonyms: [toolbox, tool box, tool case, tool chest]
    description: a metal or plastic box with a hinged lid, latches and a carrying handle on top for storing tools
    shape: box
    footprint_m: [0.35, 0.6]
    height_m: [0.15, 0.3]
    parts:
      handle: {kind: handle, synonyms: [handle, carry handle, grip], rule: {top: 0.18}}
      latch: {kind: tab, synonyms: [latch, latches, clasp, catch], rule: {band: [0.55, 0.68]}}
      lid: {kind: lid, synonyms: [lid, cover, top], rule: {top: 0.4}}
      body: {kind: body, synonyms: [body, box, side], rule: core}
    tasks:
      open: {desirable: [latch], undesirable: [handle], keywords: [unlatch, latch, toolbox]}
  duct tape:
    synonyms: [duct tape, roll of tape, tape roll, masking tape, packing tape, electrical tape]
    description: a flat ring-shaped roll of adhesive tape wound on a cardboard core, lying on the table
    shape: upright
    footprint_m: [0.05, 0.14]
    height_m: [0.015, 0.06]
    parts:
      loose end: {kind: tab, synonyms: [loose end, end, tape end, edge], rule: {protrusion: largest}}
      core: {kind: rim, synonyms: [core, hole, centre, cardboard core], rule: {top: 0.1, inner: 0.6}}
      roll: {kind: body, synonyms: [roll, body, side, outside], rule: core}
    tasks:
      use: {desirable: [roll], undesirable: [], keywords: [tape, stick, wrap, seal]}
      peel: {desirable: [loose end], undesirable: [], keywords: [peel, pull the end, find the end, unroll]}
  # ---------------------------------------------------------------- garden
  hand rake:
    synonyms: [hand rake, hand cultivator, cultivator, garden claw, hand fork]
    description: a short-handled garden tool with three to five curved metal tines for loosening soil and weeding
    shape: elongated
    footprint_m: [0.25, 0.4]
    height_m: [0.03, 0.08]
    parts:
      tines: {kind: tip, synonyms: [tines, prongs, claws, teeth, head], rule: {end: [wider, 0.4]}}
      handle: {kind: handle, synonyms: [handle, grip], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [tines], keywords: [rake, soil, weed, cultivate]}
  rake:
    synonyms: [rake, leaf rake, lawn rake, garden rake]
    description: a long-handled garden tool with a wide fan or bar of tines for gathering leaves or levelling soil
    shape: elongated
    footprint_m: [1.0, 1.8]
    height_m: [0.03, 0.15]
    parts:
      tines: {kind: tip, synonyms: [tines, teeth, head, fan], rule: {end: [wider, 0.2]}}
      handle: {kind: handle, synonyms: [handle, pole, shaft], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [tines], keywords: [rake, leaves, gather leaves, autumn]}
  hand trowel:
    synonyms: [hand trowel, garden trowel, planting trowel, transplanter, garden scoop]
    description: a small garden tool with a pointed scoop-shaped metal blade on a short handle for digging planting holes
    shape: elongated
    footprint_m: [0.25, 0.35]
    height_m: [0.03, 0.07]
    parts:
      blade: {kind: head, synonyms: [blade, scoop, head, point], rule: {end: [wider, 0.55]}}
      handle: {kind: handle, synonyms: [handle, grip], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [blade], keywords: [plant, soil, bulbs, seedlings]}
  hoe:
    synonyms: [hoe, garden hoe, dutch hoe, draw hoe]
    description: a long-handled garden tool with a flat blade set at an angle at the end for weeding and breaking soil
    shape: elongated
    footprint_m: [0.3, 1.6]
    height_m: [0.03, 0.15]
    parts:
      blade: {kind: blade, synonyms: [blade, head, edge], rule: {end: [wider, 0.15]}}
      handle: {kind: handle, synonyms: [handle, pole, shaft], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [blade], keywords: [hoe, weed, till, furrow]}
  pruning shears:
    synonyms: [pruning shears, secateurs, pruners, garden shears, hedge shears, loppers]
    description: spring-loaded garden cutters with short curved bypass blades and a safety catch between two handles, for cutting stems
    shape: elongated
    footprint_m: [0.18, 0.7]
    height_m: [0.02, 0.05]
    parts:
      blades: {kind: blade, synonyms: [blades, blade, jaws, cutting edge, hook], rule: {end: [narrower, 0.3]}}
      catch: {kind: trigger, synonyms: [catch, lock, safety catch, latch], rule: {end: [narrower, 0.3]}}
      handles: {kind: handle, synonyms: [handles, grips, arms], rule: core}
    tasks:
      use: {desirable: [handles], undesirable: [blades], keywords: [prune, branch, roses, hedge]}
  hose nozzle:
    synonyms: [hose nozzle, spray nozzle, garden hose nozzle, hose gun, spray wand]
    description: a pistol-shaped garden hose attachment with a squeeze trigger and an adjustable spray head
    shape: elongated
    footprint_m: [0.15, 0.4]
    height_m: [0.04, 0.15]
    parts:
      nozzle: {kind: nozzle, synonyms: [nozzle, spray head, head, dial], rule: {end: [taller, 0.25]}}
      connector: {kind: base, synonyms: [connector, hose connector, coupling, end], rule: {end: [shorter, 0.12]}}
      trigger: {kind: trigger, synonyms: [trigger, lever], rule: {end: [taller, 0.25]}}
      handle: {kind: handle, synonyms: [handle, grip, pistol grip], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [nozzle], keywords: [hose, wash the car, garden, jet]}
      handover: {desirable: [nozzle], undesirable: [handle]}
  garden sprayer:
    synonyms: [garden sprayer, pump sprayer, pressure sprayer, weed sprayer]
    description: a plastic tank with a pump handle on top and a hose to a spray wand for spraying plants or weedkiller
    shape: upright
    footprint_m: [0.2, 0.4]
    height_m: [0.3, 0.55]
    parts:
      wand: {kind: nozzle, synonyms: [wand, nozzle, lance, hose], rule: {protrusion: largest}}
      pump handle: {kind: handle, synonyms: [pump handle, handle, pump, plunger], rule: {top: 0.2}}
      tank: {kind: body, synonyms: [tank, body, reservoir], rule: core}
  shovel:
    synonyms: [shovel, spade, snow shovel, garden spade]
    description: a long-handled digging tool with a broad metal blade at one end and a D-shaped grip at the other
    shape: elongated
    footprint_m: [0.8, 1.6]
    height_m: [0.05, 0.2]
    parts:
      blade: {kind: head, synonyms: [blade, scoop, head, tip, edge], rule: {end: [wider, 0.25]}}
      handle: {kind: handle, synonyms: [handle, d-grip, grip, top], rule: {end: [narrower, 0.12]}}
      shaft: {kind: shaft, synonyms: [shaft, pole, stick], rule: core}
    tasks:
      use: {desirable: [handle, shaft], undesirable: [blade], keywords: [shovel, soil, snow, hole]}
      handover: {desirable: [shaft], undesirable: [blade]}
  flower pot:
    synonyms: [flower pot, plant pot, planter, flowerpot, terracotta pot]
    description: a tapered terracotta or plastic pot, often holding a plant, with a rim, a drainage hole and a saucer
    shape: upright
    footprint_m: [0.1, 0.35]
    height_m: [0.08, 0.35]
    parts:
      plant: {kind: cover, synonyms: [plant, leaves, flowers, stems, soil], rule: {top: 0.45}}
      rim: {kind: rim, synonyms: [rim, lip, edge], rule: {top: 0.55}}
      saucer: {kind: base, synonyms: [saucer, base, tray, bottom], rule: {bottom: 0.08}}
      body: {kind: body, synonyms: [body, side, pot], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [plant], keywords: [repot, sunlight, windowsill, potting soil]}
  # ---------------------------------------------------------------- office and stationery
  pen:
    synonyms: [pen, ballpoint pen, ballpoint, biro, gel pen, rollerball, click pen]
    description: a slim writing instrument with an ink tip at one end, a barrel to hold and a cap or click button
    shape: elongated
    footprint_m: [0.12, 0.16]
    height_m: [0.008, 0.016]
    parts:
      cap: {kind: cap, synonyms: [cap, lid, top, clicker, button], rule: {end: [wider, 0.3]}}
      tip: {kind: tip, synonyms: [tip, point, nib, ballpoint], rule: {end: [narrower, 0.15]}}
      barrel: {kind: handle, synonyms: [barrel, body, grip, shaft], rule: core}
  fountain pen:
    synonyms: [fountain pen, ink pen, calligraphy pen, dip pen]
    description: a pen with a metal nib fed with liquid ink from a cartridge inside its barrel, closed by a cap
    shape: elongated
    footprint_m: [0.12, 0.16]
    height_m: [0.01, 0.02]
    parts:
      cap: {kind: cap, synonyms: [cap, lid, top], rule: {end: [wider, 0.4]}}
      nib: {kind: tip, synonyms: [nib, tip, point], rule: {end: [narrower, 0.15]}}
      barrel: {kind: handle, synonyms: [barrel, body, grip, section], rule: core}
  pencil:
    synonyms: [pencil, colored pencil, coloured pencil, mechanical pencil, graphite pencil]
    description: a slim wooden writing stick with a sharpened graphite point at one end and often an eraser at the other
    shape: elongated
    footprint_m: [0.1, 0.2]
    height_m: [0.006, 0.01]
    parts:
      point: {kind: tip, synonyms: [point, tip, lead, graphite], rule: {end: [narrower, 0.15]}}
      eraser: {kind: head, synonyms: [eraser, rubber, end, top], rule: {end: [wider, 0.12]}}
      body: {kind: handle, synonyms: [body, barrel, shaft, grip], rule: core}
  marker:
    synonyms: [marker, felt-tip pen, felt-tip, felt pen, highlighter, sharpie, whiteboard marker, permanent marker, marker pen]
    description: a thick pen with a felt tip of coloured ink protected by a pull-off cap, for marking or highlighting
    shape: elongated
    footprint_m: [0.11, 0.16]
    height_m: [0.01, 0.025]
    parts:
      cap: {kind: cap, synonyms: [cap, lid, top], rule: {end: [wider, 0.35]}}
      tip: {kind: tip, synonyms: [tip, felt tip, nib, point], rule: {end: [narrower, 0.15]}}
      barrel: {kind: handle, synonyms: [barrel, body, grip], rule: core}
  crayon:
    synonyms: [crayon, wax crayon, oil pastel, chalk stick]
    description: a short stick of coloured wax or chalk wrapped in a paper sleeve, for children's drawing
    shape: elongated
    footprint_m: [0.06, 0.1]
    height_m: [0.006, 0.012]
    parts:
      tip: {kind: tip, synonyms: [tip, point], rule: {end: [narrower, 0.15]}}
      body: {kind: handle, synonyms: [body, stick], rule: core}
      wrapper: {kind: label, synonyms: [wrapper, paper, sleeve], rule: {texture: label}}
  eraser:
    synonyms: [eraser, rubber eraser, pencil eraser, whiteboard eraser, blackboard eraser]
    description: a small block of soft rubber in a paper sleeve, or a felt pad on a handle, for rubbing out marks
    shape: box
    footprint_m: [0.04, 0.16]
    height_m: [0.01, 0.05]
    parts:
      rubbing face: {kind: head, synonyms: [rubbing face, pad, felt, bottom, end], rule: {bottom: 0.3}}
      body: {kind: body, synonyms: [body, block, sleeve, back], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [rubbing face], keywords: [erase, rub out, mistake, whiteboard]}
  pencil sharpener:
    synonyms: [pencil sharpener, sharpener, crayon sharpener]
    description: a small block with a conical hole and an angled blade that shaves a pencil to a point when twisted
    shape: box
    footprint_m: [0.02, 0.08]
    height_m: [0.01, 0.04]
    parts:
      blade: {kind: blade, synonyms: [blade, edge], rule: {top: 0.15}}
      hole: {kind: rim, synonyms: [hole, opening, cone], rule: {end: [taller, 0.35]}}
      body: {kind: body, synonyms: [body, block, case], rule: core}
    tasks:
      handover: {desirable: [body], undesirable: [blade]}
  glue stick:
    synonyms: [glue stick, glue, pritt stick, paste stick]
    description: a twist-up tube of solid paper glue with a pull-off cap and a turning base
    shape: elongated
    footprint_m: [0.07, 0.12]
    height_m: [0.02, 0.035]
    parts:
      cap: {kind: cap, synonyms: [cap, lid, top], rule: {end: [wider, 0.3]}}
      twist base: {kind: knob, synonyms: [twist base, base, dial, bottom], rule: {end: [narrower, 0.12]}}
      body: {kind: body, synonyms: [body, tube, barrel], rule: core}
    tasks:
      open: {desirable: [cap], undesirable: [], keywords: [take the cap off, remove the cap, uncap the glue]}
  kitchen scissors:
    synonyms: [kitchen scissors, kitchen shears, poultry shears, herb scissors]
    description: strong scissors with thick serrated blades and large plastic finger loops for cutting food and packaging
    shape: elongated
    footprint_m: [0.18, 0.26]
    height_m: [0.008, 0.025]
    parts:
      finger loops: {kind: handle, synonyms: [finger loops, loops, handles, handle, grips], rule: {end: [wider, 0.45]}}
      blades: {kind: blade, synonyms: [blades, blade, edges, tips], rule: core}
  kids scissors:
    synonyms: [kids scissors, safety scissors, children's scissors, blunt scissors, school scissors]
    description: small children's scissors with short blunt-tipped blades and colourful plastic finger loops for cutting paper
    shape: elongated
    footprint_m: [0.1, 0.15]
    height_m: [0.005, 0.02]
    parts:
      finger loops: {kind: handle, synonyms: [finger loops, loops, handles, handle], rule: {end: [wider, 0.5]}}
      blades: {kind: blade, synonyms: [blades, blade, edges, tips], rule: core}
  hair scissors:
    synonyms: [hair scissors, hairdressing scissors, barber scissors, nail scissors, thinning scissors]
    description: slim sharp scissors with long or tiny fine blades and a finger rest for cutting hair or nails
    shape: elongated
    footprint_m: [0.08, 0.2]
    height_m: [0.005, 0.015]
    parts:
      finger loops: {kind: handle, synonyms: [finger loops, loops, handles, handle, finger rest], rule: {end: [wider, 0.38]}}
      blades: {kind: blade, synonyms: [blades, blade, edges, tips, points], rule: core}
  tape dispenser:
    synonyms: [tape dispenser, scotch tape dispenser, sellotape dispenser, desk tape dispenser]
    description: a weighted desk holder for a roll of clear sticky tape with a serrated cutting edge at the front
    shape: box
    footprint_m: [0.1, 0.2]
    height_m: [0.05, 0.1]
    parts:
      cutter: {kind: blade, synonyms: [cutter, teeth, serrated edge, blade], rule: {end: [shorter, 0.15]}}
      roll: {kind: head, synonyms: [roll, tape, tape roll], rule: {top: 0.35}}
      body: {kind: body, synonyms: [body, base, housing], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [cutter], keywords: [tape, tear, stick, wrap]}
      handover: {desirable: [body], undesirable: [cutter]}
  rubber stamp:
    synonyms: [rubber stamp, stamp, ink stamp, date stamp, self-inking stamp, hand stamp]
    description: an office tool with a wooden or plastic knob handle on top and a rubber die below that prints when pressed on paper
    shape: upright
    footprint_m: [0.03, 0.1]
    height_m: [0.05, 0.1]
    parts:
      die: {kind: head, synonyms: [die, rubber, stamp face, face, text plate], rule: {bottom: 0.25}}
      handle: {kind: handle, synonyms: [handle, knob, grip, top], rule: {top: 0.55}}
      body: {kind: body, synonyms: [body, mount, block], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [die], keywords: [stamp, ink, invoice, letter, document, date, postmark, ink pad]}
      handover: {desirable: [body], undesirable: [die]}
  stapler:
    synonyms: [stapler, desk stapler, paper stapler]
    description: a desk device with a hinged top arm that is pressed down to drive a staple through papers onto a base
    shape: elongated
    footprint_m: [0.1, 0.22]
    height_m: [0.04, 0.08]
    parts:
      head: {kind: head, synonyms: [head, front, nose, staple outlet], rule: {end: [narrower, 0.2]}}
      top: {kind: trigger, synonyms: [top, arm, top arm, lever, cap], rule: {top: 0.3}}
      base: {kind: base, synonyms: [base, anvil, bottom], rule: {bottom: 0.25}}
      body: {kind: body, synonyms: [body, magazine, back], rule: core}
    tasks:
      use: {desirable: [top], undesirable: [head], keywords: [staple, papers, fasten, bind]}
      move: {desirable: [body], undesirable: [], keywords: [refill, staples, stapler]}
  hole punch:
    synonyms: [hole punch, paper punch, puncher, two-hole punch, single hole punch]
    description: a metal desk device with a long lever handle that punches round holes through a stack of paper
    shape: box
    footprint_m: [0.1, 0.32]
    height_m: [0.04, 0.09]
    parts:
      lever: {kind: trigger, synonyms: [lever, handle, top], rule: {top: 0.4}}
      slot: {kind: rim, synonyms: [slot, paper slot, guide], rule: {band: [0.15, 0.3]}}
      base: {kind: body, synonyms: [base, body, tray, bottom], rule: core}
    tasks:
      use: {desirable: [lever], undesirable: [slot], keywords: [punch, holes, paper, binder]}
      move: {desirable: [base], undesirable: [lever], keywords: [empty the punch, confetti, hole punch]}
  binder clip:
    synonyms: [binder clip, bulldog clip, foldback clip, paper clamp]
    description: a small black steel spring clip with two folding wire handles for holding a stack of papers together
    shape: box
    footprint_m: [0.02, 0.07]
    height_m: [0.01, 0.04]
    parts:
      wire handles: {kind: handle, synonyms: [wire handles, handles, arms, levers], rule: {top: 0.5}}
      jaws: {kind: head, synonyms: [jaws, mouth, clip], rule: core}
  clipboard:
    synonyms: [clipboard, clip board, writing board]
    description: a rigid flat board with a spring clip at the top for holding sheets of paper while writing
    shape: box
    footprint_m: [0.35, 0.42]
    height_m: [0.005, 0.04]
    parts:
      clip: {kind: trigger, synonyms: [clip, spring clip, lever], rule: {top: 0.55}}
      board: {kind: body, synonyms: [board, body, edge], rule: core}
  book:
    synonyms: [book, hardcover, paperback, textbook, novel, hardback, storybook]
    description: a bound stack of printed pages between a front and back cover joined by a spine
    shape: box
    footprint_m: [0.18, 0.45]
    height_m: [0.01, 0.07]
    parts:
      cover: {kind: cover, synonyms: [cover, front cover, back cover, jacket], rule: {top: 0.12}}
      spine: {kind: handle, synonyms: [spine, back, binding], rule: {top: 0.12}}
      pages: {kind: body, synonyms: [pages, body, paper, edges], rule: core}
    tasks:
      use: {desirable: [spine, cover], undesirable: [pages], keywords: [page, put away, bookshelf, chapter]}
  notebook:
    synonyms: [notebook, notepad, writing pad, jotter, spiral notebook, exercise book, diary]
    description: a book of blank or lined paper for writing notes, bound with a spiral wire or stitched cover
    shape: box
    footprint_m: [0.15, 0.4]
    height_m: [0.003, 0.03]
    parts:
      spiral: {kind: strap, synonyms: [spiral, binding, wire, rings, spine], rule: {top: 0.2}}
      cover: {kind: cover, synonyms: [cover, front, back], rule: {top: 0.35}}
      pages: {kind: body, synonyms: [pages, body, paper, sheets], rule: core}
    tasks:
      use: {desirable: [cover], undesirable: [pages], keywords: [note, take notes, jot]}
  envelope:
    synonyms: [envelope, letter, padded envelope, mailer]
    description: a flat paper sleeve for a letter with a gummed triangular flap to seal it and an address on the front
    shape: box
    footprint_m: [0.15, 0.4]
    height_m: [0.001, 0.02]
    parts:
      flap: {kind: tab, synonyms: [flap, seal, back], rule: {top: 0.3}}
      body: {kind: body, synonyms: [body, edge, corner], rule: core}
      address: {kind: label, synonyms: [address, stamp, front], rule: {texture: label}}
    tasks:
      open: {desirable: [flap], undesirable: [], keywords: [tear open, letter, unseal the envelope]}
  letter opener:
    synonyms: [letter opener, paper knife, envelope opener]
    description: a blunt flat knife-like blade with a handle, slid under an envelope's flap to slit it open
    shape: elongated
    footprint_m: [0.15, 0.26]
    height_m: [0.004, 0.02]
    parts:
      handle: {kind: handle, synonyms: [handle, grip, hilt], rule: {end: [taller, 0.45]}}
      blade: {kind: blade, synonyms: [blade, edge, tip, point], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [blade], keywords: [slit, open the envelope, open the letter, open the post, mail]}
  # ---------------------------------------------------------------- laboratory
  pipette:
    synonyms: [pipette, micropipette, pipettor, dropper, eye dropper]
    description: a hand-held laboratory tool that draws up and dispenses a measured small volume of liquid through a thin tip, with a plunger on top
    shape: elongated
    footprint_m: [0.1, 0.3]
    height_m: [0.01, 0.05]
    parts:
      tip: {kind: tip, synonyms: [tip, nozzle, cone, shaft], rule: {end: [narrower, 0.3]}}
      plunger: {kind: trigger, synonyms: [plunger, button, bulb], rule: {end: [wider, 0.15]}}
      body: {kind: handle, synonyms: [body, handle, grip, barrel], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [tip], keywords: [microlitre, microliter, millilitre, dispense, aspirate, drops, sample]}
  beaker:
    synonyms: [beaker, glass beaker, lab beaker, measuring beaker, conical flask, erlenmeyer flask]
    description: a cylindrical laboratory glass with a flat base, volume markings and a small pouring lip at the rim
    shape: upright
    footprint_m: [0.04, 0.16]
    height_m: [0.06, 0.2]
    parts:
      rim: {kind: rim, synonyms: [rim, lip, spout, opening], rule: {top: 0.1}}
      body: {kind: body, synonyms: [body, side, sides, base, markings], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [rim], keywords: [solution, chemical, reagent, experiment, lab]}
  # ---------------------------------------------------------------- electronics
  computer mouse:
    synonyms: [computer mouse, mouse, wireless mouse, optical mouse]
    description: a palm-sized computer pointing device with two buttons, a scroll wheel and often a cable
    shape: box
    footprint_m: [0.08, 0.14]
    height_m: [0.025, 0.05]
    parts:
      cable: {kind: strap, synonyms: [cable, cord, wire, tail], rule: {end: [narrower, 0.12]}}
      buttons: {kind: trigger, synonyms: [buttons, button, left button, right button, click], rule: {end: [narrower, 0.45]}}
      scroll wheel: {kind: knob, synonyms: [scroll wheel, wheel], rule: {end: [narrower, 0.45]}}
      shell: {kind: body, synonyms: [shell, body, housing, sides], rule: core}
    tasks:
      use: {desirable: [shell], undesirable: [cable], keywords: [scroll, cursor, computer, double-click]}
  keyboard:
    synonyms: [keyboard, computer keyboard, wireless keyboard, keypad]
    description: a flat rectangular computer input device with rows of typing keys in a plastic frame
    shape: box
    footprint_m: [0.3, 0.5]
    height_m: [0.015, 0.045]
    parts:
      keys: {kind: trigger, synonyms: [keys, key, buttons, space bar], rule: {top: 0.35}}
      cable: {kind: strap, synonyms: [cable, cord, wire], rule: {top: 0.35}}
      frame: {kind: body, synonyms: [frame, body, edge, case], rule: core}
    tasks:
      use: {desirable: [frame], undesirable: [keys], keywords: [desk, computer, keyboard]}
      type: {desirable: [keys], undesirable: [], keywords: [type, typing, press a key, enter, space]}
  calculator:
    synonyms: [calculator, pocket calculator, desk calculator, scientific calculator]
    description: a small flat electronic device with a numeric keypad and a display for doing arithmetic
    shape: box
    footprint_m: [0.1, 0.22]
    height_m: [0.005, 0.03]
    parts:
      display: {kind: screen, synonyms: [display, screen, solar panel], rule: {end: [taller, 0.3]}}
      buttons: {kind: trigger, synonyms: [buttons, keys, keypad], rule: {top: 0.3}}
      body: {kind: body, synonyms: [body, case, edge], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [display], keywords: [calculate, compute, numbers, sum]}
  phone:
    synonyms: [phone, mobile phone, smartphone, cell phone, cellphone, iphone, mobile]
    description: a thin rectangular handheld smartphone with a touchscreen on the front, side buttons and a camera on the back
    shape: box
    footprint_m: [0.12, 0.19]
    height_m: [0.007, 0.015]
    parts:
      screen: {kind: screen, synonyms: [screen, display, touchscreen, front], rule: {top: 0.2}}
      buttons: {kind: trigger, synonyms: [buttons, button, power button, volume buttons], rule: {top: 0.2}}
      case: {kind: body, synonyms: [case, body, back, edges, sides], rule: core}
    tasks:
      use: {desirable: [case], undesirable: [screen], keywords: [call, text, answer, charge]}
  tablet:
    synonyms: [tablet, ipad, e-reader, kindle, tablet computer]
    description: a flat rectangular touchscreen computer or e-reader larger than a phone, with a thin bezel case
    shape: box
    footprint_m: [0.18, 0.38]
    height_m: [0.006, 0.02]
    parts:
      screen: {kind: screen, synonyms: [screen, display, touchscreen, front], rule: {top: 0.2}}
      buttons: {kind: trigger, synonyms: [buttons, button, home button], rule: {top: 0.2}}
      case: {kind: body, synonyms: [case, body, back, edges, bezel], rule: core}
    tasks:
      use: {desirable: [case], undesirable: [screen], keywords: [browse, watch, swipe, charge]}
  laptop:
    synonyms: [laptop, notebook computer, laptop computer, macbook, chromebook]
    description: a folding portable computer whose hinged lid holds the screen over a base with keyboard and touchpad
    shape: box
    footprint_m: [0.35, 0.48]
    height_m: [0.015, 0.04]
    parts:
      screen: {kind: lid, synonyms: [screen, lid, display, monitor], rule: {top: 0.4}}
      keyboard: {kind: trigger, synonyms: [keyboard, keys, touchpad, trackpad], rule: {top: 0.4}}
      base: {kind: body, synonyms: [base, body, chassis, bottom, edges], rule: core}
    tasks:
      use: {desirable: [base], undesirable: [screen, keyboard], keywords: [pack, bag, work]}
      open: {desirable: [screen], undesirable: [keyboard], keywords: [unfold, lift the lid, flip open]}
  remote control:
    synonyms: [remote control, remote, tv remote, clicker, remote controller]
    description: a slim handheld plastic wand with rows of buttons that controls a television or device by infrared
    shape: elongated
    footprint_m: [0.14, 0.24]
    height_m: [0.015, 0.03]
    parts:
      emitter: {kind: tip, synonyms: [emitter, front, infrared, top end], rule: {end: [wider, 0.12]}}
      buttons: {kind: trigger, synonyms: [buttons, button, keys, power button], rule: {top: 0.15}}
      body: {kind: body, synonyms: [body, case, back, handle], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [emitter], keywords: [change channel, tv, volume, channel]}
      handover: {desirable: [body], undesirable: [buttons]}
  game controller:
    synonyms: [game controller, gamepad, joystick, controller, joypad, playstation controller]
    description: a handheld video game controller with two grips, thumbsticks, a directional pad and buttons
    shape: box
    footprint_m: [0.14, 0.2]
    height_m: [0.04, 0.07]
    parts:
      thumbsticks: {kind: knob, synonyms: [thumbsticks, sticks, analog sticks, joysticks], rule: {top: 0.2}}
      buttons: {kind: trigger, synonyms: [buttons, triggers, d-pad, bumpers], rule: {top: 0.3}}
      grips: {kind: handle, synonyms: [grips, handles, handle], rule: {bottom: 0.45}}
      body: {kind: body, synonyms: [body, middle, case], rule: core}
    tasks:
      use: {desirable: [grips], undesirable: [thumbsticks], keywords: [game, video game, gaming]}
  headphones:
    synonyms: [headphones, headset, over-ear headphones, gaming headset]
    description: a pair of padded ear cups joined by an arched headband, sometimes with a cable, for listening to audio
    shape: elongated
    footprint_m: [0.18, 0.28]
    height_m: [0.05, 0.12]
    parts:
      headband: {kind: handle, synonyms: [headband, band, arch, top], rule: {bottom: 0.45}}
      cable: {kind: strap, synonyms: [cable, cord, wire, jack], rule: {bottom: 0.45}}
      ear cups: {kind: body, synonyms: [ear cups, earcups, cups, cushions, speakers, earpads], rule: core}
    tasks:
      use: {desirable: [headband], undesirable: [ear cups], keywords: [wear, put on, listen, headset on]}
      handover: {desirable: [ear cups], undesirable: [cable]}
  earbuds:
    synonyms: [earbuds, earphones, in-ear headphones, airpods, earbud case]
    description: small in-ear headphones in a pocket-sized charging case with a hinged lid, or joined by a thin cable
    shape: box
    footprint_m: [0.04, 0.08]
    height_m: [0.02, 0.04]
    parts:
      lid: {kind: lid, synonyms: [lid, case lid, top], rule: {top: 0.45}}
      buds: {kind: tip, synonyms: [buds, earpieces, tips], rule: {top: 0.45}}
      case: {kind: body, synonyms: [case, body, charging case], rule: core}
    tasks:
      handover: {desirable: [case], undesirable: [buds]}
  charger:
    synonyms: [charger, phone charger, power adapter, charging plug, wall plug, usb charger]
    description: a small block plug with metal prongs that goes into a wall socket and a cable to charge a device
    shape: box
    footprint_m: [0.04, 0.1]
    height_m: [0.02, 0.04]
    parts:
      prongs: {kind: tip, synonyms: [prongs, pins, plug pins, plug], rule: {end: [taller, 0.15]}}
      cable: {kind: strap, synonyms: [cable, cord, wire, lead], rule: {end: [shorter, 0.15]}}
      body: {kind: body, synonyms: [body, block, brick, housing], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [prongs], keywords: [plug in, charge, unplug, socket]}
  usb stick:
    synonyms: [usb stick, flash drive, thumb drive, usb drive, memory stick, pen drive]
    description: a small thumb-sized storage device with a metal usb connector at one end under a cap
    shape: elongated
    footprint_m: [0.03, 0.07]
    height_m: [0.005, 0.015]
    parts:
      cap: {kind: cap, synonyms: [cap, cover, lid], rule: {end: [wider, 0.3]}}
      connector: {kind: tip, synonyms: [connector, plug, usb plug, metal end], rule: {end: [wider, 0.3]}}
      body: {kind: body, synonyms: [body, case, housing], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [connector], keywords: [plug in, insert, copy, port]}
  power bank:
    synonyms: [power bank, portable charger, battery bank, external battery]
    description: a flat rectangular rechargeable battery block with usb ports and a power button for charging phones
    shape: box
    footprint_m: [0.08, 0.18]
    height_m: [0.01, 0.03]
    parts:
      ports: {kind: rim, synonyms: [ports, port, socket, usb port, end], rule: {end: [taller, 0.12]}}
      button: {kind: trigger, synonyms: [button, power button, switch], rule: {end: [taller, 0.12]}}
      body: {kind: body, synonyms: [body, case, housing], rule: core}
  bluetooth speaker:
    synonyms: [bluetooth speaker, portable speaker, speaker, smart speaker]
    description: a portable speaker with a fabric or metal grille, control buttons and sometimes a carrying strap
    shape: upright
    footprint_m: [0.08, 0.3]
    height_m: [0.06, 0.25]
    parts:
      strap: {kind: strap, synonyms: [strap, loop, lanyard, handle], rule: {protrusion: largest}}
      buttons: {kind: trigger, synonyms: [buttons, button, controls, volume], rule: {top: 0.08}}
      grille: {kind: cover, synonyms: [grille, grill, mesh, speaker cover, front], rule: {band: [0.1, 0.9]}}
      body: {kind: body, synonyms: [body, housing, case], rule: core}
  camera:
    synonyms: [camera, digital camera, dslr, compact camera, mirrorless camera, film camera]
    description: a handheld camera body with a protruding lens on the front, a shutter button on top and a hand grip
    shape: box
    footprint_m: [0.1, 0.2]
    height_m: [0.06, 0.12]
    parts:
      grip: {kind: handle, synonyms: [grip, hand grip, handle, right side], rule: {end: [wider, 0.25]}}
      shutter: {kind: trigger, synonyms: [shutter, shutter button, button], rule: {end: [wider, 0.25]}}
      lens: {kind: screen, synonyms: [lens, lens barrel, front, glass], rule: {end: [wider, 0.25]}}
      strap: {kind: strap, synonyms: [strap, neck strap, lanyard], rule: {end: [wider, 0.25]}}
      body: {kind: body, synonyms: [body, housing, top], rule: core}
    tasks:
      use: {desirable: [grip], undesirable: [lens], keywords: [photo, picture, shoot, snap]}
      handover: {desirable: [body], undesirable: [lens]}
  wristwatch:
    synonyms: [wristwatch, watch, smartwatch, wrist watch, fitness tracker]
    description: a small timepiece with a round or square face and a side crown, worn on the wrist with a strap
    shape: elongated
    footprint_m: [0.04, 0.26]
    height_m: [0.008, 0.03]
    parts:
      face: {kind: screen, synonyms: [face, dial, screen, glass, display], rule: {top: 0.2}}
      case: {kind: body, synonyms: [case, body, bezel], rule: {top: 0.6}}
      crown: {kind: knob, synonyms: [crown, button, winder], rule: {top: 0.6}}
      strap: {kind: strap, synonyms: [strap, band, bracelet, buckle], rule: core}
    tasks:
      use: {desirable: [strap], undesirable: [face], keywords: [wear, put on, strap on, wrist]}
      handover: {desirable: [case], undesirable: [face]}
  glasses:
    synonyms: [glasses, eyeglasses, spectacles, specs, sunglasses, reading glasses, goggles]
    description: a pair of lenses in a frame that rests on the nose with two folding temple arms over the ears
    shape: elongated
    footprint_m: [0.12, 0.16]
    height_m: [0.02, 0.05]
    parts:
      temples: {kind: handle, synonyms: [temples, arms, temple arms, earpieces, legs], rule: {end: [taller, 0.15]}}
      lenses: {kind: screen, synonyms: [lenses, lens, glass], rule: {end: [taller, 0.15]}}
      frame: {kind: body, synonyms: [frame, bridge, rims, front], rule: core}
    tasks:
      use: {desirable: [temples, frame], undesirable: [lenses], keywords: [wear, put on, see, fold]}
      handover: {desirable: [frame], undesirable: [lenses]}
  # ---------------------------------------------------------------- toys
  toy car:
    synonyms: [toy car, model car, matchbox car, toy truck, hot wheels, toy vehicle]
    description: a small plastic or die-cast model of a car or truck with four rolling wheels
    shape: box
    footprint_m: [0.06, 0.3]
    height_m: [0.02, 0.12]
    parts:
      wheels: {kind: base, synonyms: [wheels, wheel, tyres, tires], rule: {bottom: 0.3}}
      roof: {kind: head, synonyms: [roof, top, cabin], rule: {top: 0.3}}
      body: {kind: body, synonyms: [body, chassis, sides, car], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [wheels], keywords: [drive, race, vroom, push]}
  toy airplane:
    synonyms: [toy airplane, toy plane, model plane, toy aeroplane, toy jet]
    description: a small plastic or wooden model airplane with a fuselage, two wings and a tail fin
    shape: elongated
    footprint_m: [0.1, 0.4]
    height_m: [0.03, 0.1]
    parts:
      tail: {kind: tip, synonyms: [tail, tail fin, fin], rule: {end: [taller, 0.15]}}
      wings: {kind: limb, synonyms: [wings, wing], rule: {bottom: 0.45}}
      body: {kind: body, synonyms: [body, fuselage], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [wings], keywords: [fly, zoom, swoop]}
      handover: {desirable: [body], undesirable: []}
  rubber duck:
    synonyms: [rubber duck, rubber ducky, bath duck, duck toy, squeaky duck]
    description: a small yellow squeaky rubber bath toy shaped like a duck with a round head and orange beak
    shape: upright
    footprint_m: [0.06, 0.12]
    height_m: [0.05, 0.11]
    parts:
      beak: {kind: tip, synonyms: [beak, bill], rule: {protrusion: highest}}
      head: {kind: head, synonyms: [head, face], rule: {top: 0.45}}
      body: {kind: body, synonyms: [body, belly, tail], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [head], keywords: [squeak, bath, float]}
      handover: {desirable: [body], undesirable: []}
  ball:
    synonyms: [ball, rubber ball, toy ball, bouncy ball, beach ball, playground ball]
    description: a round rubber or plastic toy ball for throwing, bouncing, catching and rolling
    shape: upright
    footprint_m: [0.04, 0.3]
    height_m: [0.04, 0.3]
    parts:
      body: {kind: body, synonyms: [body, surface, side, ball], rule: core}
      label: {kind: label, synonyms: [label, logo, print], rule: {texture: label}}
    tasks:
      use: {desirable: [body], undesirable: [], keywords: [throw, catch, bounce, kick]}
  tennis ball:
    synonyms: [tennis ball, squash ball, dog ball]
    description: a fuzzy yellow-green felt-covered hollow rubber ball used in tennis and as a dog toy
    shape: upright
    footprint_m: [0.055, 0.075]
    height_m: [0.055, 0.075]
    parts:
      body: {kind: body, synonyms: [body, felt, fuzz, surface], rule: core}
      label: {kind: label, synonyms: [label, logo, seam], rule: {texture: label}}
    tasks:
      use: {desirable: [body], undesirable: [], keywords: [throw, fetch, bounce, tennis]}
  baseball:
    synonyms: [baseball, softball, cricket ball, golf ball]
    description: a small hard ball covered in white leather with red stitching, or a dimpled golf ball, for sport
    shape: upright
    footprint_m: [0.04, 0.1]
    height_m: [0.04, 0.1]
    parts:
      body: {kind: body, synonyms: [body, leather, surface], rule: core}
      stitching: {kind: label, synonyms: [stitching, seams, stitches, dimples], rule: {texture: label}}
    tasks:
      use: {desirable: [body], undesirable: [], keywords: [throw, pitch, catch, putt]}
  soccer ball:
    synonyms: [soccer ball, football, basketball, volleyball, rugby ball]
    description: a large inflated sports ball of leather or synthetic panels with a valve, used for football or basketball
    shape: upright
    footprint_m: [0.18, 0.3]
    height_m: [0.18, 0.3]
    parts:
      valve: {kind: tab, synonyms: [valve, air valve, inflation hole]}
      panels: {kind: body, synonyms: [panels, body, surface, skin]}
    tasks:
      use: {desirable: [panels], undesirable: [], keywords: [kick, dribble, shoot, header]}
      inflate: {desirable: [valve], undesirable: [], keywords: [inflate, pump, air, deflate]}
  doll:
    synonyms: [doll, action figure, barbie, baby doll, figurine, toy figure]
    description: a toy figure of a person with a head, moveable arms and legs and a body, often dressed in clothes
    shape: elongated
    footprint_m: [0.08, 0.5]
    height_m: [0.03, 0.12]
    parts:
      head: {kind: head, synonyms: [head, face, hair], rule: {end: [taller, 0.2]}}
      legs: {kind: limb, synonyms: [legs, leg, feet, foot], rule: {end: [shorter, 0.45]}}
      arms: {kind: limb, synonyms: [arms, arm, hands, hand], rule: {bottom: 0.5}}
      body: {kind: body, synonyms: [body, torso, waist, dress], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [head], keywords: [dress, hug, pose]}
      wave: {desirable: [arms], undesirable: [], keywords: [wave, arm, hand up]}
      handover: {desirable: [body], undesirable: []}
  building block:
    synonyms: [building block, toy block, wooden block, alphabet block, stacking block, foam block]
    description: a wooden or plastic toy cube with letters or pictures on its faces, stacked by children to build towers
    shape: box
    footprint_m: [0.03, 0.12]
    height_m: [0.025, 0.1]
    parts:
      body: {kind: body, synonyms: [body, block, sides, edges], rule: core}
      faces: {kind: label, synonyms: [faces, letters, pictures, print], rule: {texture: label}}
    tasks:
      use: {desirable: [body], undesirable: [], keywords: [stack, build, tower, sort]}
  lego brick:
    synonyms: [lego brick, lego, duplo, toy brick, interlocking brick]
    description: a small plastic interlocking toy brick with round studs on top and hollow tubes underneath
    shape: box
    footprint_m: [0.015, 0.08]
    height_m: [0.01, 0.04]
    parts:
      studs: {kind: tip, synonyms: [studs, bumps, knobs, top], rule: {top: 0.15}}
      underside: {kind: base, synonyms: [underside, tubes, bottom], rule: {bottom: 0.1}}
      body: {kind: body, synonyms: [body, sides, brick], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [studs, underside], keywords: [build, snap, connect, attach]}
      handover: {desirable: [body], undesirable: []}
  rubik's cube:
    synonyms: [rubik's cube, puzzle cube, magic cube, speed cube]
    description: a cube puzzle of small coloured cubelets whose rows and layers twist to scramble and solve the colours
    shape: box
    footprint_m: [0.07, 0.1]
    height_m: [0.05, 0.07]
    parts:
      top layer: {kind: knob, synonyms: [top layer, layer, top face, row], rule: {top: 0.34}}
      body: {kind: body, synonyms: [body, sides, cube, faces], rule: core}
    tasks:
      use: {desirable: [body, top layer], undesirable: [], keywords: [solve, twist, scramble, puzzle]}
  yo-yo:
    synonyms: [yo-yo, yoyo, yo yo toy]
    description: a toy of two joined round discs with a string wound around the axle that spins up and down
    shape: upright
    footprint_m: [0.05, 0.07]
    height_m: [0.03, 0.045]
    parts:
      string: {kind: strap, synonyms: [string, cord, loop, finger loop], rule: {protrusion: largest}}
      body: {kind: body, synonyms: [body, discs, halves, sides], rule: core}
    tasks:
      use: {desirable: [string], undesirable: [], keywords: [spin, throw, walk the dog, yo-yo]}
  spinning top:
    synonyms: [spinning top, toy top, whirligig, dreidel, beyblade]
    description: a toy with a wide round body, a stem to twist by hand on top and a point underneath to spin on
    shape: upright
    footprint_m: [0.03, 0.1]
    height_m: [0.03, 0.1]
    parts:
      stem: {kind: knob, synonyms: [stem, handle, top, grip], rule: {top: 0.3}}
      point: {kind: tip, synonyms: [point, tip, bottom], rule: {bottom: 0.25}}
      body: {kind: body, synonyms: [body, disc, crown], rule: core}
    tasks:
      use: {desirable: [stem], undesirable: [point], keywords: [spin, twirl, launch]}
      handover: {desirable: [body], undesirable: [point]}
  baby rattle:
    synonyms: [baby rattle, rattle, teether, shaker toy]
    description: a baby toy with a handle and a hollow rounded head filled with beads that rattles when shaken
    shape: elongated
    footprint_m: [0.08, 0.18]
    height_m: [0.03, 0.06]
    parts:
      head: {kind: head, synonyms: [head, ball, bell, rattle], rule: {end: [wider, 0.4]}}
      handle: {kind: handle, synonyms: [handle, grip, ring], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [head], keywords: [shake, rattle, baby, soothe]}
  water gun:
    synonyms: [water gun, squirt gun, water pistol, super soaker, toy gun]
    description: a plastic toy pistol with a water tank that squirts a jet from its nozzle when the trigger is pulled
    shape: elongated
    footprint_m: [0.15, 0.6]
    height_m: [0.05, 0.18]
    parts:
      nozzle: {kind: nozzle, synonyms: [nozzle, muzzle, barrel, tip], rule: {end: [narrower, 0.15]}}
      handle: {kind: handle, synonyms: [handle, grip, pistol grip], rule: {bottom: 0.5}}
      trigger: {kind: trigger, synonyms: [trigger], rule: {bottom: 0.5}}
      tank: {kind: body, synonyms: [tank, reservoir, body], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [nozzle], keywords: [squirt, shoot, water fight]}
  # ---------------------------------------------------------------- sport
  tennis racket:
    synonyms: [tennis racket, tennis racquet, racket, racquet, badminton racket, squash racket]
    description: a sports racket with an oval frame of tight strings on a thin throat and a wrapped handle grip
    shape: elongated
    footprint_m: [0.55, 0.72]
    height_m: [0.02, 0.04]
    parts:
      head: {kind: head, synonyms: [head, frame, face], rule: {end: [wider, 0.45]}}
      strings: {kind: strings, synonyms: [strings, string bed], rule: {inside: [head, 0.25]}}
      handle: {kind: handle, synonyms: [handle, grip], rule: {end: [narrower, 0.3]}}
      throat: {kind: shaft, synonyms: [throat, neck, shaft], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [head, strings], keywords: [swing, tennis, rally, forehand]}
      handover: {desirable: [head, throat], undesirable: [handle]}  # held by its frame and throat, the grip offered
  ping pong paddle:
    synonyms: [ping pong paddle, table tennis bat, ping pong bat, table tennis racket, paddle]
    description: a small round wooden table tennis bat covered in rubber on both faces with a short handle
    shape: elongated
    footprint_m: [0.24, 0.28]
    height_m: [0.01, 0.03]
    parts:
      blade: {kind: head, synonyms: [blade, face, rubber, head], rule: {end: [wider, 0.6]}}
      handle: {kind: handle, synonyms: [handle, grip], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [blade], keywords: [ping pong, table tennis, rally]}
  baseball bat:
    synonyms: [baseball bat, bat, softball bat, cricket bat, wooden bat]
    description: a long smooth club of wood or aluminium, thick at the barrel end and thin at the taped handle
    shape: elongated
    footprint_m: [0.6, 1.0]
    height_m: [0.05, 0.1]
    parts:
      barrel: {kind: head, synonyms: [barrel, sweet spot, end, thick end], rule: {end: [taller, 0.4]}}
      knob: {kind: base, synonyms: [knob, end cap, bottom], rule: {end: [shorter, 0.12]}}
      handle: {kind: handle, synonyms: [handle, grip, thin end], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [barrel], keywords: [swing, bat, home run, baseball]}
  golf club:
    synonyms: [golf club, putter, iron club, golf driver]
    description: a long thin steel shaft with a rubber grip at the top and a heavy flat club head at the bottom
    shape: elongated
    footprint_m: [0.8, 1.2]
    height_m: [0.04, 0.12]
    parts:
      club head: {kind: head, synonyms: [club head, head, face, clubface], rule: {end: [wider, 0.12]}}
      grip: {kind: handle, synonyms: [grip, handle], rule: {end: [narrower, 0.25]}}
      shaft: {kind: shaft, synonyms: [shaft], rule: core}
    tasks:
      use: {desirable: [grip], undesirable: [club head], keywords: [swing, putt, golf, tee off]}
  dumbbell:
    synonyms: [dumbbell, dumbell, hand weight, free weight, barbell]
    description: a short bar handle with a heavy weight plate or ball at each end, lifted in one hand for exercise
    shape: elongated
    footprint_m: [0.2, 0.45]
    height_m: [0.06, 0.2]
    parts:
      weights: {kind: head, synonyms: [weights, plates, bells, ends, heads], rule: {top: 0.55}}
      handle: {kind: handle, synonyms: [handle, bar, grip], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [weights], keywords: [curl, exercise, workout, reps]}
  kettlebell:
    synonyms: [kettlebell, kettle bell, kettlebell weight]
    description: a heavy cast-iron ball weight with a flat base and a thick loop handle on top, swung for exercise
    shape: upright
    footprint_m: [0.15, 0.3]
    height_m: [0.18, 0.32]
    parts:
      handle: {kind: handle, synonyms: [handle, horn, loop, grip], rule: {top: 0.35}}
      base: {kind: base, synonyms: [base, bottom, flat], rule: {bottom: 0.08}}
      body: {kind: body, synonyms: [body, bell, ball], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [], keywords: [swing, exercise, workout, squat]}
  frisbee:
    synonyms: [frisbee, flying disc, disc, flying saucer toy]
    description: a light plastic flying disc with a curled rim that is thrown spinning through the air
    shape: upright
    footprint_m: [0.2, 0.3]
    height_m: [0.02, 0.04]
    parts:
      rim: {kind: rim, synonyms: [rim, edge, lip], rule: {bottom: 0.75}}
      top: {kind: body, synonyms: [top, body, centre, face], rule: core}
    tasks:
      use: {desirable: [rim], undesirable: [top], keywords: [throw, catch, fling, flick]}
      handover: {desirable: [top], undesirable: [rim]}
  jump rope:
    synonyms: [jump rope, skipping rope, speed rope, skip rope]
    description: a long rope or cable with a short handle at each end, turned over the head to skip
    shape: elongated
    footprint_m: [0.2, 1.5]
    height_m: [0.02, 0.06]
    parts:
      handles: {kind: handle, synonyms: [handles, handle, grips], rule: {top: 0.5}}
      rope: {kind: strap, synonyms: [rope, cord, cable, line], rule: core}
    tasks:
      use: {desirable: [handles], undesirable: [rope], keywords: [skip, jump, exercise, workout]}
  helmet:
    synonyms: [helmet, bike helmet, bicycle helmet, hard hat, cycling helmet]
    description: a rigid protective head shell with foam padding, chin strap and buckle, worn for cycling or building work
    shape: upright
    footprint_m: [0.25, 0.35]
    height_m: [0.15, 0.25]
    parts:
      strap: {kind: strap, synonyms: [strap, chin strap, buckle], rule: {protrusion: lowest}}
      visor: {kind: rim, synonyms: [visor, brim, peak, front edge], rule: {protrusion: largest}}
      shell: {kind: body, synonyms: [shell, body, dome, outside], rule: core}
    tasks:
      use: {desirable: [shell], undesirable: [strap], keywords: [wear, ride, bike, protect]}
  # ---------------------------------------------------------------- lighting, home and misc
  umbrella:
    synonyms: [umbrella, brolly, parasol, folding umbrella, golf umbrella]
    description: a folding rain shelter of fabric canopy stretched over ribs on a central shaft with a curved handle and pointed tip
    shape: elongated
    footprint_m: [0.25, 1.0]
    height_m: [0.04, 0.12]
    parts:
      # folded, the canopy bunches towards the tip: handle and tip lie far from and near the bulk (a straight handle
      # is narrower than the canopy's end, so "wider" took the tip's end)
      handle: {kind: handle, synonyms: [handle, grip, crook, hook], rule: {end: [far, 0.25]}}
      tip: {kind: tip, synonyms: [tip, ferrule, point, end], rule: {end: [near, 0.06]}}
      canopy: {kind: cover, synonyms: [canopy, fabric, cover, ribs], rule: {section: thick}}
      button: {kind: trigger, synonyms: [button, catch, runner, release], rule: {end: [far, 0.25]}}
      shaft: {kind: shaft, synonyms: [shaft, pole, stick], rule: core}
    tasks:
      open: {desirable: [handle], undesirable: [canopy, tip], keywords: [unfold, rain, shelter, put up]}
      hang: {desirable: [shaft], undesirable: [canopy], keywords: [umbrella stand, hang it up, coat hook]}
      handover: {desirable: [canopy], undesirable: [handle, tip], keywords: [hand, pass, give, offer, lend, to our guest]}
  candle:
    synonyms: [candle, pillar candle, taper candle, tealight, scented candle, candle jar]
    description: a cylinder of wax with a central wick on top that is lit to give light or scent
    shape: upright
    footprint_m: [0.03, 0.12]
    height_m: [0.02, 0.3]
    parts:
      wick: {kind: tip, synonyms: [wick, flame, top], rule: {top: 0.1, inner: 0.25}}
      base: {kind: base, synonyms: [base, bottom, holder], rule: {bottom: 0.08}}
      body: {kind: body, synonyms: [body, wax, side, jar], rule: core}
    tasks:
      use: {desirable: [body, base], undesirable: [wick], keywords: [blow out, wick, burn, scented]}
      handover: {desirable: [body], undesirable: [wick]}
  candle holder:
    synonyms: [candle holder, candlestick, candelabra, tealight holder]
    description: a metal, glass or ceramic stand with a cup or spike on top to hold a candle upright
    shape: upright
    footprint_m: [0.06, 0.2]
    height_m: [0.04, 0.35]
    parts:
      cup: {kind: rim, synonyms: [cup, socket, top, holder], rule: {top: 0.2}}
      base: {kind: base, synonyms: [base, foot, bottom], rule: {bottom: 0.15}}
      stem: {kind: handle, synonyms: [stem, shaft, column, neck], rule: core}
  lamp:
    synonyms: [lamp, table lamp, desk lamp, reading lamp, bedside lamp, night light]
    description: an electric light with a shade over a bulb on a stem or arm standing on a weighted base, with a switch
    shape: upright
    footprint_m: [0.12, 0.45]
    height_m: [0.25, 0.7]
    parts:
      shade: {kind: cover, synonyms: [shade, lampshade, head, bulb], rule: {top: 0.45}}
      base: {kind: base, synonyms: [base, foot, stand, bottom], rule: {bottom: 0.1}}
      switch: {kind: trigger, synonyms: [switch, button, pull chain, knob], rule: {bottom: 0.1}}
      stem: {kind: body, synonyms: [stem, arm, neck, pole, body], rule: core}
    tasks:
      use: {desirable: [stem], undesirable: [shade], keywords: [adjust, angle, lampshade, reading light]}
  light bulb:
    synonyms: [light bulb, lightbulb, bulb, led bulb, lamp bulb]
    description: a fragile glass bulb that gives light, with a metal screw or bayonet base that fits into a lamp socket
    shape: upright
    footprint_m: [0.05, 0.12]
    height_m: [0.08, 0.14]
    parts:
      base: {kind: base, synonyms: [base, screw base, metal base, cap, thread], rule: {bottom: 0.3}}
      glass: {kind: body, synonyms: [glass, bulb, globe, body], rule: core}
    tasks:
      use: {desirable: [glass], undesirable: [base], keywords: [screw in, unscrew, change, replace, socket, fitting, blown]}
      handover: {desirable: [glass], undesirable: []}
  cool box:
    synonyms: [cool box, cooler, cooler box, cool bag, ice chest, esky]
    description: an insulated plastic box with a hinged or lift-off lid and a carry handle for keeping food and drinks cold
    shape: box
    footprint_m: [0.35, 0.7]
    height_m: [0.25, 0.45]
    parts:
      handle: {kind: handle, synonyms: [handle, carry handle, handles, grip], rule: {top: 0.15}}
      lid: {kind: lid, synonyms: [lid, top, cover], rule: {top: 0.2}}
      box: {kind: body, synonyms: [box, body, side, sides], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [lid], keywords: [picnic, ice packs, cold drinks, beach]}
  lantern:
    synonyms: [lantern, camping lantern, camping light, storm lantern, oil lamp]
    description: a portable lamp with a glass or plastic globe around the light, a base and a carrying bail handle on top
    shape: upright
    footprint_m: [0.1, 0.22]
    height_m: [0.15, 0.35]
    parts:
      handle: {kind: handle, synonyms: [handle, bail, loop, hook], rule: {top: 0.2}}
      knob: {kind: knob, synonyms: [knob, dial, switch, wick knob], rule: {protrusion: largest}}
      globe: {kind: screen, synonyms: [globe, glass, chimney, light], rule: {band: [0.3, 0.8]}}
      base: {kind: body, synonyms: [base, body, tank, bottom], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [globe], keywords: [camp, camping, lantern light]}
  headlamp:
    synonyms: [headlamp, head torch, head lamp, headlight]
    description: a small battery light on an elastic head strap with a tilting lamp housing and a top button
    shape: box
    footprint_m: [0.06, 0.25]
    height_m: [0.02, 0.06]
    parts:
      strap: {kind: strap, synonyms: [strap, headband, band, elastic], rule: {bottom: 0.35}}
      lamp: {kind: screen, synonyms: [lamp, lens, light, front], rule: {top: 0.5}}
      button: {kind: trigger, synonyms: [button, switch], rule: {top: 0.5}}
      housing: {kind: body, synonyms: [housing, body, battery box], rule: core}
    tasks:
      use: {desirable: [strap], undesirable: [lamp], keywords: [wear, head, camping, dark]}
  penlight:
    synonyms: [penlight, pen light, pen torch, tactical flashlight, keychain light]
    description: a slim pen-sized or small tactical metal flashlight with a lens at one end, a tail button and a clip
    shape: elongated
    footprint_m: [0.08, 0.16]
    height_m: [0.01, 0.03]
    parts:
      head: {kind: head, synonyms: [head, lens, bulb, front], rule: {end: [taller, 0.25]}}
      button: {kind: trigger, synonyms: [button, tail switch, switch, clicker], rule: {end: [shorter, 0.1]}}
      barrel: {kind: handle, synonyms: [barrel, body, grip, clip], rule: core}
    tasks:
      use: {desirable: [barrel], undesirable: [head], keywords: [shine, examine, pupils]}
  alarm clock:
    synonyms: [alarm clock, clock, table clock, bedside clock, desk clock]
    description: a small bedside clock with a face or digital display, a snooze button on top and feet or a stand
    shape: upright
    footprint_m: [0.08, 0.2]
    height_m: [0.06, 0.18]
    parts:
      button: {kind: trigger, synonyms: [button, snooze button, snooze, bells, top], rule: {top: 0.15}}
      feet: {kind: base, synonyms: [feet, base, stand, legs], rule: {bottom: 0.1}}
      face: {kind: screen, synonyms: [face, display, dial, screen, hands], rule: {top: 0.15}}
      body: {kind: body, synonyms: [body, case, housing, back], rule: core}
    tasks:
      snooze: {desirable: [button], undesirable: [], keywords: [snooze, stop the alarm, turn off the alarm, silence]}
      use: {desirable: [body], undesirable: [face], keywords: [set the alarm, time, wind, wake up]}
  vase:
    synonyms: [vase, flower vase, bud vase, urn]
    description: a decorative ceramic or glass vessel with a narrow neck and open mouth, for holding cut flowers in water
    shape: upright
    footprint_m: [0.06, 0.25]
    height_m: [0.12, 0.45]
    parts:
      flowers: {kind: cover, synonyms: [flowers, stems, bouquet, plant], rule: {top: 0.45}}
      rim: {kind: rim, synonyms: [rim, mouth, lip, opening], rule: {top: 0.5}}
      neck: {kind: shaft, synonyms: [neck, throat], rule: {band: [0.38, 0.5]}}
      base: {kind: base, synonyms: [base, foot, bottom], rule: {bottom: 0.05}}
      body: {kind: body, synonyms: [body, belly, side], rule: core}
    tasks:
      use: {desirable: [body, neck], undesirable: [flowers, rim], keywords: [flowers, arrange, bouquet, display]}
  picture frame:
    synonyms: [picture frame, photo frame, frame, picture]
    description: a rectangular wooden or metal border with glass over a photo and a fold-out stand or hook at the back
    shape: box
    footprint_m: [0.12, 0.5]
    height_m: [0.01, 0.35]
    parts:
      glass: {kind: screen, synonyms: [glass, photo, picture, front], rule: {band: [0.15, 0.85]}}
      stand: {kind: base, synonyms: [stand, back stand, easel, hook], rule: {band: [0.15, 0.85]}}
      frame: {kind: body, synonyms: [frame, border, edge, edges], rule: core}
    tasks:
      use: {desirable: [frame], undesirable: [glass], keywords: [display, straighten, photo, picture]}
      hang: {desirable: [frame], undesirable: [glass], keywords: [nail, wall, picture hook]}
  lighter:
    synonyms: [lighter, cigarette lighter, zippo, bic lighter, pocket lighter]
    description: a small handheld flame maker with a fuel body, a flame outlet on top and a spark wheel or button
    shape: upright
    footprint_m: [0.02, 0.05]
    height_m: [0.05, 0.09]
    parts:
      nozzle: {kind: nozzle, synonyms: [nozzle, flame, top, chimney], rule: {top: 0.12}}
      wheel: {kind: trigger, synonyms: [wheel, spark wheel, button, striker, lever], rule: {top: 0.25}}
      body: {kind: body, synonyms: [body, case, fuel tank], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [nozzle], keywords: [ignite, flame, spark, cigarette]}
  grill lighter:
    synonyms: [grill lighter, utility lighter, bbq lighter, long lighter, candle lighter, stove lighter]
    description: a long-necked lighter with a pistol handle and trigger and the flame outlet at the far end of a thin wand
    shape: elongated
    footprint_m: [0.2, 0.3]
    height_m: [0.02, 0.05]
    parts:
      nozzle: {kind: nozzle, synonyms: [nozzle, tip, flame, wand end], rule: {end: [narrower, 0.1]}}
      handle: {kind: handle, synonyms: [handle, grip], rule: {end: [wider, 0.4]}}
      trigger: {kind: trigger, synonyms: [trigger, button], rule: {end: [wider, 0.4]}}
      wand: {kind: shaft, synonyms: [wand, neck, barrel], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [nozzle, wand], keywords: [ignite, grill, barbecue, burner]}
      handover: {desirable: [wand], undesirable: [nozzle, handle]}
  matchbox:
    synonyms: [matchbox, box of matches, matches, match box]
    description: a small cardboard box of wooden matches whose inner tray pushes out of a sleeve with rough striking strips
    shape: box
    footprint_m: [0.05, 0.12]
    height_m: [0.015, 0.03]
    parts:
      drawer: {kind: lid, synonyms: [drawer, tray, inside], rule: {end: [shorter, 0.15]}}
      sleeve: {kind: body, synonyms: [sleeve, body, box, cover], rule: core}
      striker: {kind: label, synonyms: [striker, striking strip, side strip], rule: {texture: label}}
    tasks:
      open: {desirable: [drawer], undesirable: [], keywords: [take a match, push out the tray, strike a match]}
  key:
    synonyms: [key, house key, door key, car key, padlock key]
    description: a small flat metal key with a notched blade that turns a lock and a wide bow to hold it by
    shape: elongated
    footprint_m: [0.04, 0.09]
    height_m: [0.002, 0.01]
    parts:
      bow: {kind: handle, synonyms: [bow, head, handle, grip, ring hole], rule: {end: [wider, 0.4]}}
      blade: {kind: tip, synonyms: [blade, bit, teeth, shank, notches], rule: core}
    tasks:
      use: {desirable: [bow], undesirable: [blade], keywords: [unlock, turn the key, insert, keyhole]}
      handover: {desirable: [blade], undesirable: [bow]}
  key fob:
    synonyms: [key fob, keychain, key ring, remote key, car remote, bunch of keys]
    description: a bunch of keys on a metal ring or a small plastic car remote fob with buttons, on a key ring
    shape: box
    footprint_m: [0.04, 0.14]
    height_m: [0.01, 0.03]
    parts:
      ring: {kind: strap, synonyms: [ring, key ring, loop, chain], rule: {end: [narrower, 0.2]}}
      buttons: {kind: trigger, synonyms: [buttons, button, lock button, unlock button], rule: {top: 0.25}}
      body: {kind: body, synonyms: [body, fob, case, keys], rule: core}
  padlock:
    synonyms: [padlock, lock, combination lock, bike lock, luggage lock]
    description: a portable lock with a U-shaped steel shackle that snaps into a solid body opened by a key or dial
    shape: upright
    footprint_m: [0.03, 0.08]
    height_m: [0.04, 0.1]
    parts:
      shackle: {kind: handle, synonyms: [shackle, loop, hoop, u-bar], rule: {top: 0.4}}
      keyhole: {kind: knob, synonyms: [keyhole, dial, dials, combination], rule: {bottom: 0.1}}
      body: {kind: body, synonyms: [body, case, lock body], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [shackle], keywords: [unlock, combination, secure, shackle]}
      hang: {desirable: [body], undesirable: [shackle], keywords: [latch, locker, gate]}
      open: {desirable: [body], undesirable: [shackle], keywords: [unlock the padlock, open the lock, open the padlock]}
  bag:
    synonyms: [bag, handbag, tote bag, shopping bag, purse, carrier bag, paper bag, gift bag]
    description: a soft bag of fabric, leather, plastic or paper with an open or zipped top and one or two carrying handles
    shape: upright
    footprint_m: [0.2, 0.55]
    height_m: [0.15, 0.45]
    parts:
      handles: {kind: handle, synonyms: [handles, handle, straps, strap, loops], rule: {top: 0.3}}
      opening: {kind: rim, synonyms: [opening, top, mouth, zip], rule: {top: 0.38}}
      body: {kind: body, synonyms: [body, side, bottom], rule: core}
    tasks:
      use: {desirable: [handles], undesirable: [], keywords: [shop, groceries, tote]}
  backpack:
    synonyms: [backpack, rucksack, school bag, knapsack, daypack, schoolbag]
    description: a fabric bag carried on the back with two shoulder straps, a top grab handle and zipped pockets
    shape: upright
    footprint_m: [0.3, 0.5]
    height_m: [0.3, 0.55]
    parts:
      straps: {kind: strap, synonyms: [straps, shoulder straps, strap], rule: {protrusion: largest}}
      top handle: {kind: handle, synonyms: [top handle, handle, grab loop, loop], rule: {top: 0.08}}
      zipper: {kind: tab, synonyms: [zipper, zip, zip pull, puller], rule: {top: 0.08}}
      body: {kind: body, synonyms: [body, pack, front, pocket], rule: core}
    tasks:
      use: {desirable: [top handle], undesirable: [straps], keywords: [school, pick up the backpack, grab handle]}
      wear: {desirable: [straps], undesirable: [zipper], keywords: [wear, put on, shoulder]}
  briefcase:
    synonyms: [briefcase, attache case, laptop bag, document case, satchel]
    description: a flat rectangular leather or hard-shell case with a carrying handle and latches for documents or a laptop
    shape: box
    footprint_m: [0.4, 0.55]
    height_m: [0.08, 0.35]
    parts:
      handle: {kind: handle, synonyms: [handle, grip], rule: {top: 0.15}}
      latches: {kind: tab, synonyms: [latches, latch, clasps, lock], rule: {top: 0.22}}
      body: {kind: body, synonyms: [body, case, side], rule: core}
  basket:
    synonyms: [basket, wicker basket, picnic basket, shopping basket, fruit basket, laundry basket]
    description: a woven wicker or plastic container with an open top and one arched or two side handles
    shape: upright
    footprint_m: [0.2, 0.6]
    height_m: [0.1, 0.45]
    parts:
      handle: {kind: handle, synonyms: [handle, handles, arch, grips], rule: {top: 0.35}}
      rim: {kind: rim, synonyms: [rim, edge, top], rule: {top: 0.45}}
      body: {kind: body, synonyms: [body, side, weave], rule: core}
  wallet:
    synonyms: [wallet, billfold, card holder, coin purse]
    description: a small flat folding leather case with slots for cards and banknotes, sometimes with a snap flap
    shape: box
    footprint_m: [0.1, 0.2]
    height_m: [0.01, 0.03]
    parts:
      flap: {kind: lid, synonyms: [flap, snap, clasp, fold], rule: {top: 0.35}}
      body: {kind: body, synonyms: [body, leather, side, spine], rule: core}
  credit card:
    synonyms: [credit card, bank card, debit card, id card, card, gift card]
    description: a thin flat plastic card the size of a palm with an embossed number, a chip and a magnetic stripe
    shape: box
    footprint_m: [0.09, 0.11]
    height_m: [0.0005, 0.003]
    parts:
      body: {kind: body, synonyms: [body, card, edge, edges], rule: core}
      chip: {kind: label, synonyms: [chip, number, stripe, magnetic stripe, print], rule: {texture: label}}
  gift box:
    synonyms: [gift box, present, gift, wrapped present, present box]
    description: a wrapped box with a ribbon and bow, or a decorated box with a lift-off lid, given as a present
    shape: box
    footprint_m: [0.1, 0.5]
    height_m: [0.05, 0.35]
    parts:
      bow: {kind: strap, synonyms: [bow, ribbon, ribbons], rule: {top: 0.22}}
      lid: {kind: lid, synonyms: [lid, top, cover], rule: {top: 0.38}}
      body: {kind: body, synonyms: [body, box, side, wrapping paper], rule: core}
    tasks:
      open: {desirable: [bow, lid], undesirable: [], keywords: [unwrap, untie, ribbon]}
  cardboard box:
    synonyms: [cardboard box, shipping box, package, parcel, moving box, delivery box, amazon box]
    description: a brown corrugated cardboard box with folding top flaps, sealed with tape and a shipping label
    shape: box
    footprint_m: [0.2, 0.8]
    height_m: [0.08, 0.6]
    parts:
      flaps: {kind: lid, synonyms: [flaps, flap, top, lid, tape], rule: {top: 0.08}}
      body: {kind: body, synonyms: [body, side, sides, corner, edges], rule: core}
      label: {kind: label, synonyms: [label, shipping label, address], rule: {texture: label}}
      barcode: {kind: barcode, synonyms: [barcode, bar code, tracking code], rule: {texture: barcode}}
  piggy bank:
    synonyms: [piggy bank, money box, coin bank, savings jar]
    description: a ceramic or plastic pig-shaped money box with a coin slot on its back and four little legs
    shape: upright
    footprint_m: [0.12, 0.25]
    height_m: [0.08, 0.18]
    parts:
      slot: {kind: rim, synonyms: [slot, coin slot, top], rule: {top: 0.06}}
      legs: {kind: limb, synonyms: [legs, feet, snout, ears], rule: {bottom: 0.25}}
      plug: {kind: cap, synonyms: [plug, stopper, bottom plug], rule: {bottom: 0.25}}
      body: {kind: body, synonyms: [body, belly, pig, side], rule: core}
    tasks:
      use: {desirable: [body], undesirable: [slot], keywords: [save, coins, money, put in]}
  coat hanger:
    synonyms: [coat hanger, clothes hanger, hanger, wire hanger]
    description: a triangular wooden, plastic or wire frame with a hook on top for hanging clothes on a rail
    shape: elongated
    footprint_m: [0.35, 0.48]
    height_m: [0.01, 0.04]
    parts:
      hook: {kind: head, synonyms: [hook, top, neck], rule: {bottom: 0.35}}
      bar: {kind: handle, synonyms: [bar, crossbar, rung, bottom bar], rule: {bottom: 0.7}}
      body: {kind: body, synonyms: [body, shoulders, arms, frame], rule: core}
    tasks:
      hang: {desirable: [body], undesirable: [hook], keywords: [rail, closet, wardrobe]}
      use: {desirable: [body, bar], undesirable: [hook], keywords: [hang up, shirt, clothes, coat]}
  desk fan:
    synonyms: [desk fan, fan, electric fan, table fan, handheld fan]
    description: an electric fan with spinning blades inside a wire guard on a stand with a base and speed buttons
    shape: upright
    footprint_m: [0.12, 0.4]
    height_m: [0.15, 0.5]
    parts:
      guard: {kind: cover, synonyms: [guard, cage, grille, blades, head], rule: {top: 0.65}}
      base: {kind: base, synonyms: [base, foot, bottom], rule: {bottom: 0.1}}
      switch: {kind: trigger, synonyms: [switch, buttons, button, knob, speed control], rule: {bottom: 0.1}}
      stand: {kind: body, synonyms: [stand, neck, pole, body], rule: core}
    tasks:
      move: {desirable: [stand, base], undesirable: [guard], keywords: [move the fan, turn the fan, fan]}
      use: {desirable: [stand], undesirable: [guard], keywords: [cool, blow, aim, breeze]}
  clothes iron:
    synonyms: [clothes iron, iron, steam iron, travel iron]
    description: an electric household appliance with a hot flat metal soleplate, a closed handle, a temperature dial and a water tank
    shape: upright
    footprint_m: [0.2, 0.32]
    height_m: [0.1, 0.18]
    parts:
      soleplate: {kind: base, synonyms: [soleplate, plate, bottom, hot plate], rule: {bottom: 0.15}}
      handle: {kind: handle, synonyms: [handle, grip], rule: {top: 0.3}}
      steam button: {kind: trigger, synonyms: [steam button, button, spray button], rule: {top: 0.3}}
      dial: {kind: knob, synonyms: [dial, knob, temperature dial], rule: {top: 0.42}}
      body: {kind: body, synonyms: [body, tank, water tank], rule: core}
    tasks:
      use: {desirable: [handle], undesirable: [soleplate], keywords: [iron, shirt, wrinkles, crease]}
      press: {desirable: [handle], undesirable: [soleplate], keywords: [press the shirt, press clothes, press trousers]}
      handover: {desirable: [body], undesirable: [soleplate, handle]}
  hot water bottle:
    synonyms: [hot water bottle, hot-water bag, heat pack]
    description: a flat rubber bag filled with hot water for warmth, with a narrow neck and a screw stopper
    shape: box
    footprint_m: [0.25, 0.4]
    height_m: [0.03, 0.08]
    parts:
      stopper: {kind: cap, synonyms: [stopper, cap, plug, top], rule: {end: [narrower, 0.1]}}
      neck: {kind: shaft, synonyms: [neck], rule: {end: [narrower, 0.25]}}
      body: {kind: body, synonyms: [body, bag, cover], rule: core}
