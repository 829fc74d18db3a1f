# Report of the default segmenter: training and held-out metrics (docs/segmenter.md).
model: models/seg/default.pt (copy of best.pt, epoch 15 of 18)
how: 'docs/segmenter.md, ''The default checkpoint: how it was made'''
training:
  train_files: 513
  val_files: 128
  train_seconds_1_thread: 415.4
  class_weights:
  - 0.8977
  - 0.8333
  - 3.4034
  - 0.8664
  - 3.2415
  - 6.0458
  - 0.9866
  val_split:
    miou: 0.8397
    pixel_accuracy: 0.9701
    iou:
      stable: 0.9596
      granular: 0.9325
      poor_foothold: 0.5417
      high_resistance: 0.9802
      obstacle: 0.8517
      water: 0.6412
      background: 0.9707
  history:
  - epoch: 1
    loss: 1.4607
    val_miou: 0.5051
    val_pixel_accuracy: 0.8899
  - epoch: 2
    loss: 0.9376
    val_miou: 0.6062
    val_pixel_accuracy: 0.8878
  - epoch: 3
    loss: 0.4798
    val_miou: 0.5579
    val_pixel_accuracy: 0.8228
  - epoch: 4
    loss: 0.3443
    val_miou: 0.7616
    val_pixel_accuracy: 0.9504
  - epoch: 5
    loss: 0.242
    val_miou: 0.7849
    val_pixel_accuracy: 0.9578
  - epoch: 6
    loss: 0.2288
    val_miou: 0.5741
    val_pixel_accuracy: 0.8255
  - epoch: 7
    loss: 0.2088
    val_miou: 0.8099
    val_pixel_accuracy: 0.961
  - epoch: 8
    loss: 0.2349
    val_miou: 0.79
    val_pixel_accuracy: 0.9493
  - epoch: 9
    loss: 0.1496
    val_miou: 0.8189
    val_pixel_accuracy: 0.9612
  - epoch: 10
    loss: 0.141
    val_miou: 0.8233
    val_pixel_accuracy: 0.9656
  - epoch: 11
    loss: 0.2024
    val_miou: 0.8098
    val_pixel_accuracy: 0.9617
  - epoch: 12
    loss: 0.1416
    val_miou: 0.829
    val_pixel_accuracy: 0.966
  - epoch: 13
    loss: 0.1249
    val_miou: 0.8187
    val_pixel_accuracy: 0.9638
  - epoch: 14
    loss: 0.1212
    val_miou: 0.8316
    val_pixel_accuracy: 0.9672
  - epoch: 15
    loss: 0.1655
    val_miou: 0.8397
    val_pixel_accuracy: 0.9701
  - epoch: 16
    loss: 0.1099
    val_miou: 0.8325
    val_pixel_accuracy: 0.9688
  - epoch: 17
    loss: 0.1255
    val_miou: 0.8326
    val_pixel_accuracy: 0.9691
  - epoch: 18
    loss: 0.0973
    val_miou: 0.8385
    val_pixel_accuracy: 0.9695
held_out:
  'normal: segtest s5':
    miou: 0.8317
    pixel_accuracy: 0.9744
    iou:
      stable: 0.9237
      granular: 0.971
      poor_foothold: 0.8368
      high_resistance: 0.9552
      obstacle: 0.7931
      water: 0.3699
      background: 0.9722
    pixels: 4684800
  'normal: scenario3_day s5':
    miou: 0.9173
    pixel_accuracy: 0.9818
    iou:
      stable: 0.947
      granular: 0.9837
      poor_foothold: 0.0
      high_resistance: 0.9193
      obstacle: 0.7661
      water: 0.0
      background: 0.9703
    pixels: 4684800
  'normal: both':
    miou: 0.8267
    pixel_accuracy: 0.9781
    iou:
      stable: 0.9372
      granular: 0.977
      poor_foothold: 0.832
      high_resistance: 0.9343
      obstacle: 0.7766
      water: 0.3583
      background: 0.9712
    pixels: 9369600
  'low light: segtest gain 0.2 s5':
    miou: 0.3617
    pixel_accuracy: 0.7324
    iou:
      stable: 0.7764
      granular: 0.9519
      poor_foothold: 0.0
      high_resistance: 0.7495
      obstacle: 0.0379
      water: 0.0161
      background: 0.0
    pixels: 4684800
  'low light: scenario3 (0.12-0.45) s5':
    miou: 0.5705
    pixel_accuracy: 0.7646
    iou:
      stable: 0.9178
      granular: 0.9648
      poor_foothold: 0.0
      high_resistance: 0.8134
      obstacle: 0.1553
      water: 0.0
      background: 0.0012
    pixels: 4684800
  'blur 15 px: both normal':
    miou: 0.8138
    pixel_accuracy: 0.9766
    iou:
      stable: 0.9351
      granular: 0.9764
      poor_foothold: 0.8132
      high_resistance: 0.9338
      obstacle: 0.6976
      water: 0.374
      background: 0.9668
    pixels: 9369600
inference_ms_320x240_1_thread: 13.6
