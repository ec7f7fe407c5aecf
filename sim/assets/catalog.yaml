# Object classes of the simulated world (synthetic sizes, not measured products).
# size: [width, depth, height] in metres (width along the shelf, depth into it, height up);
# colour: RGBA in 0..1; marker: ArUco id in DICT_4X4_250, printed on the front face and the top.
dictionary: DICT_4X4_250
default: {size: [0.08, 0.08, 0.12], colour: [0.6, 0.6, 0.6, 1.0]}
first_free_marker: 100
objects:
  # groceries (the 22 survey item types and the new object "cake mix")
  beans:          {marker: 0,  size: [0.075, 0.075, 0.11], colour: [0.55, 0.25, 0.15, 1]}
  bread:          {marker: 1,  size: [0.20, 0.11, 0.10],   colour: [0.85, 0.65, 0.35, 1]}
  candy:          {marker: 2,  size: [0.10, 0.05, 0.14],   colour: [0.95, 0.45, 0.70, 1]}
  cereal:         {marker: 3,  size: [0.19, 0.07, 0.20],   colour: [0.95, 0.80, 0.20, 1]}
  coffee:         {marker: 4,  size: [0.10, 0.10, 0.14],   colour: [0.35, 0.20, 0.10, 1]}
  corn:           {marker: 5,  size: [0.075, 0.075, 0.11], colour: [0.70, 0.80, 0.20, 1]}
  flour:          {marker: 6,  size: [0.12, 0.08, 0.18],   colour: [0.92, 0.90, 0.85, 1]}
  honey:          {marker: 7,  size: [0.07, 0.07, 0.12],   colour: [0.85, 0.55, 0.10, 1]}
  jam:            {marker: 8,  size: [0.07, 0.07, 0.09],   colour: [0.70, 0.10, 0.20, 1]}
  maple syrup:    {marker: 9,  size: [0.08, 0.06, 0.17],   colour: [0.60, 0.30, 0.05, 1]}
  olive oil:      {marker: 10, size: [0.07, 0.07, 0.19],   colour: [0.35, 0.50, 0.15, 1]}
  pancake mix:    {marker: 11, size: [0.14, 0.06, 0.19],   colour: [0.90, 0.70, 0.45, 1]}
  pasta:          {marker: 12, size: [0.12, 0.06, 0.18],   colour: [0.20, 0.35, 0.75, 1]}
  pepper:         {marker: 13, size: [0.06, 0.06, 0.10],   colour: [0.15, 0.15, 0.15, 1]}
  rice:           {marker: 14, size: [0.12, 0.07, 0.17],   colour: [0.85, 0.85, 0.75, 1]}
  salt:           {marker: 15, size: [0.07, 0.07, 0.12],   colour: [0.30, 0.55, 0.85, 1]}
  spices:         {marker: 16, size: [0.06, 0.06, 0.10],   colour: [0.90, 0.45, 0.10, 1]}
  sugar:          {marker: 17, size: [0.11, 0.07, 0.16],   colour: [0.95, 0.95, 0.95, 1]}
  tea:            {marker: 18, size: [0.12, 0.07, 0.07],   colour: [0.30, 0.60, 0.35, 1]}
  tomato sauce:   {marker: 19, size: [0.08, 0.08, 0.12],   colour: [0.85, 0.15, 0.10, 1]}
  tuna:           {marker: 20, size: [0.085, 0.085, 0.05], colour: [0.55, 0.65, 0.75, 1]}
  vinegar:        {marker: 21, size: [0.07, 0.07, 0.19],   colour: [0.75, 0.70, 0.55, 1]}
  cake mix:       {marker: 22, size: [0.14, 0.06, 0.19],   colour: [0.80, 0.35, 0.55, 1]}
  # toys
  teddy bear:         {marker: 30, size: [0.15, 0.12, 0.20], colour: [0.65, 0.45, 0.25, 1]}
  plush rabbit:       {marker: 31, size: [0.12, 0.10, 0.18], colour: [0.90, 0.88, 0.85, 1]}
  plush dog:          {marker: 32, size: [0.14, 0.12, 0.14], colour: [0.75, 0.60, 0.40, 1]}
  plush elephant:     {marker: 33, size: [0.16, 0.12, 0.15], colour: [0.60, 0.62, 0.68, 1]}
  superhero figure:   {marker: 34, size: [0.06, 0.05, 0.15], colour: [0.80, 0.10, 0.15, 1]}
  robot figure:       {marker: 35, size: [0.07, 0.05, 0.15], colour: [0.55, 0.60, 0.65, 1]}
  knight figure:      {marker: 36, size: [0.06, 0.05, 0.15], colour: [0.50, 0.50, 0.55, 1]}
  pirate figure:      {marker: 37, size: [0.06, 0.05, 0.15], colour: [0.25, 0.20, 0.15, 1]}
  ball:               {marker: 38, size: [0.10, 0.10, 0.10], colour: [0.95, 0.30, 0.20, 1]}
  toy car:            {marker: 39, size: [0.12, 0.06, 0.05], colour: [0.15, 0.45, 0.85, 1]}
  toy truck:          {marker: 40, size: [0.16, 0.08, 0.08], colour: [0.20, 0.60, 0.30, 1]}
  race car:           {marker: 41, size: [0.12, 0.06, 0.045], colour: [0.90, 0.80, 0.10, 1]}
  fire truck:         {marker: 42, size: [0.18, 0.08, 0.09], colour: [0.85, 0.10, 0.10, 1]}
  flashlight:         {marker: 43, size: [0.16, 0.05, 0.05], colour: [0.25, 0.25, 0.30, 1]}
  picture book:       {marker: 44, size: [0.20, 0.16, 0.03], colour: [0.40, 0.70, 0.90, 1]}
  comic book:         {marker: 45, size: [0.17, 0.13, 0.02], colour: [0.95, 0.60, 0.20, 1]}
  puzzle book:        {marker: 46, size: [0.18, 0.15, 0.03], colour: [0.55, 0.35, 0.70, 1]}
  small red brick:    {marker: 47, size: [0.06, 0.06, 0.04], colour: [0.85, 0.10, 0.10, 1]}
  large red brick:    {marker: 48, size: [0.12, 0.06, 0.06], colour: [0.85, 0.10, 0.10, 1]}
  small blue brick:   {marker: 49, size: [0.06, 0.06, 0.04], colour: [0.10, 0.25, 0.85, 1]}
  large blue brick:   {marker: 50, size: [0.12, 0.06, 0.06], colour: [0.10, 0.25, 0.85, 1]}
  large yellow brick: {marker: 51, size: [0.12, 0.06, 0.06], colour: [0.95, 0.85, 0.10, 1]}
  red wheel block:    {marker: 52, size: [0.06, 0.06, 0.05], colour: [0.85, 0.10, 0.10, 1]}
  blue car base block: {marker: 53, size: [0.16, 0.08, 0.04], colour: [0.10, 0.25, 0.85, 1]}
  yellow window block: {marker: 54, size: [0.06, 0.04, 0.06], colour: [0.95, 0.85, 0.10, 1]}
  red door block:     {marker: 55, size: [0.08, 0.04, 0.12], colour: [0.85, 0.10, 0.10, 1]}
