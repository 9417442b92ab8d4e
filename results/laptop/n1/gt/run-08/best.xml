<?xml version="1.0" encoding="UTF-8"?>
<genome version="1">
  <lrf orientation="35" range="140" threshold="210" />
  <horizontal>
    <sub>
      <div>
        <div>
          <mul>
            <mul>
              <div>
                <const value="1.6438433521835996" />
                <const value="1.5381641930437975" />
              </div>
              <mul>
                <time />
                <const value="1.7421716458639172" />
              </mul>
            </mul>
            <sub>
              <mul>
                <const value="1.0235201671653242" />
                <segment_id />
              </mul>
              <div>
                <div>
                  <cos>
                    <add>
                      <pi />
                      <time />
                    </add>
                  </cos>
                  <mul>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                    <cos>
                      <segment_id />
                    </cos>
                  </mul>
                </div>
                <add>
                  <cos>
                    <segment_id />
                  </cos>
                  <mul>
                    <pi />
                    <pi />
                  </mul>
                </add>
              </div>
            </sub>
          </mul>
          <div>
            <add>
              <sub>
                <pi />
                <pi />
              </sub>
              <cos>
                <time />
              </cos>
            </add>
            <add>
              <div>
                <const value="1.004602132233101" />
                <const value="0.3846603529647703" />
              </div>
              <add>
                <time />
                <pi />
              </add>
            </add>
          </div>
        </div>
        <div>
          <div>
            <div>
              <sin>
                <const value="0.611764592281647" />
              </sin>
              <mul>
                <const value="1.6153006449490683" />
                <pi />
              </mul>
            </div>
            <mul>
              <sin>
                <const value="0.2849989127472956" />
              </sin>
              <sub>
                <pi />
                <const value="0.7643985286681381" />
              </sub>
            </mul>
          </div>
          <div>
            <const value="1.6438433521835996" />
            <const value="1.5381641930437975" />
          </div>
        </div>
      </div>
      <add>
        <sin>
          <time />
        </sin>
        <mul>
          <add>
            <div>
              <div>
                <mul>
                  <pi />
                  <lrf />
                </mul>
                <div>
                  <segment_id />
                  <lrf />
                </div>
              </div>
              <div>
                <add>
                  <sub>
                    <div>
                      <sub>
                        <sub>
                          <lrf />
                          <segment_id />
                        </sub>
                        <sub>
                          <const value="1.6729850815418936" />
                          <segment_id />
                        </sub>
                      </sub>
                      <add>
                        <add>
                          <pi />
                          <time />
                        </add>
                        <sub>
                          <add>
                            <sin>
                              <sub>
                                <const value="0.4235060037393721" />
                                <lrf />
                              </sub>
                            </sin>
                            <div>
                              <add>
                                <pi />
                                <time />
                              </add>
                              <sin>
                                <lrf />
                              </sin>
                            </div>
                          </add>
                          <div>
                            <mul>
                              <sin>
                                <pi />
                              </sin>
                              <div>
                                <time />
                                <segment_id />
                              </div>
                            </mul>
                            <sin>
                              <segment_id />
                            </sin>
                          </div>
                        </sub>
                      </add>
                    </div>
                    <add>
                      <sub>
                        <add>
                          <div>
                            <const value="0.015499101275646687" />
                            <mul>
                              <segment_id />
                              <const value="0.3898145331810636" />
                            </mul>
                          </div>
                          <const value="0.7798546227521248" />
                        </add>
                        <sin>
                          <const value="0.3093677862979993" />
                        </sin>
                      </sub>
                      <mul>
                        <mul>
                          <time />
                          <pi />
                        </mul>
                        <div>
                          <lrf />
                          <lrf />
                        </div>
                      </mul>
                    </add>
                  </sub>
                  <sub>
                    <sub>
                      <sub>
                        <cos>
                          <pi />
                        </cos>
                        <div>
                          <pi />
                          <lrf />
                        </div>
                      </sub>
                      <sub>
                        <cos>
                          <time />
                        </cos>
                        <div>
                          <const value="0.23741364590357317" />
                          <segment_id />
                        </div>
                      </sub>
                    </sub>
                    <sin>
                      <sub>
                        <sub>
                          <const value="1.4671033759552947" />
                          <const value="1.8875278422071502" />
                        </sub>
                        <mul>
                          <lrf />
                          <lrf />
                        </mul>
                      </sub>
                    </sin>
                  </sub>
                </add>
                <mul>
                  <sub>
                    <sin>
                      <sub>
                        <const value="0.3698517382324811" />
                        <const value="1.1805848925220344" />
                      </sub>
                    </sin>
                    <div>
                      <div>
                        <lrf />
                        <pi />
                      </div>
                      <sin>
                        <lrf />
                      </sin>
                    </div>
                  </sub>
                  <mul>
                    <sin>
                      <lrf />
                    </sin>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </mul>
                </mul>
              </div>
            </div>
            <mul>
              <mul>
                <div>
                  <segment_id />
                  <lrf />
                </div>
                <sin>
                  <const value="0.7795971348004982" />
                </sin>
              </mul>
              <div>
                <add>
                  <segment_id />
                  <segment_id />
                </add>
                <mul>
                  <segment_id />
                  <const value="1.2497924899074646" />
                </mul>
              </div>
            </mul>
          </add>
          <sub>
            <add>
              <sub>
                <cos>
                  <segment_id />
                </cos>
                <div>
                  <pi />
                  <const value="0.15612842586031306" />
                </div>
              </sub>
              <sub>
                <div>
                  <add>
                    <lrf />
                    <pi />
                  </add>
                  <add>
                    <lrf />
                    <segment_id />
                  </add>
                </div>
                <div>
                  <div>
                    <time />
                    <pi />
                  </div>
                  <sub>
                    <add>
                      <sin>
                        <mul>
                          <segment_id />
                          <segment_id />
                        </mul>
                      </sin>
                      <div>
                        <add>
                          <lrf />
                          <const value="0.8437885429224046" />
                        </add>
                        <sin>
                          <lrf />
                        </sin>
                      </div>
                    </add>
                    <add>
                      <mul>
                        <sin>
                          <time />
                        </sin>
                        <sub>
                          <const value="1.286144872343836" />
                          <lrf />
                        </sub>
                      </mul>
                      <sin>
                        <const value="0.07747926760630719" />
                      </sin>
                    </add>
                  </sub>
                </div>
              </sub>
            </add>
            <mul>
              <segment_id />
              <lrf />
            </mul>
          </sub>
        </mul>
      </add>
    </sub>
  </horizontal>
  <vertical>
    <div>
      <sub>
        <sub>
          <mul>
            <sub>
              <pi />
              <const value="1.5420665824269102" />
            </sub>
            <sin>
              <sub>
                <time />
                <pi />
              </sub>
            </sin>
          </mul>
          <cos>
            <cos>
              <sub>
                <segment_id />
                <segment_id />
              </sub>
            </cos>
          </cos>
        </sub>
        <add>
          <sub>
            <cos>
              <add>
                <pi />
                <time />
              </add>
            </cos>
            <mul>
              <cos>
                <time />
              </cos>
              <sin>
                <time />
              </sin>
            </mul>
          </sub>
          <sin>
            <sub>
              <sub>
                <pi />
                <const value="1.5420665824269102" />
              </sub>
              <add>
                <const value="1.4691452214337513" />
                <segment_id />
              </add>
            </sub>
          </sin>
        </add>
      </sub>
      <div>
        <div>
          <segment_id />
          <const value="1.1446286872887832" />
        </div>
        <add>
          <mul>
            <sub>
              <add>
                <lrf />
                <segment_id />
              </add>
              <cos>
                <mul>
                  <const value="0.9454759627673626" />
                  <adf />
                </mul>
              </cos>
            </sub>
            <sin>
              <sin>
                <div>
                  <adf />
                  <adf />
                </div>
              </sin>
            </sin>
          </mul>
          <mul>
            <div>
              <sin>
                <div>
                  <time />
                  <segment_id />
                </div>
              </sin>
              <div>
                <sin>
                  <const value="0.15804232863754852" />
                </sin>
                <cos>
                  <const value="1.8129521093807948" />
                </cos>
              </div>
            </div>
            <cos>
              <mul>
                <div>
                  <adf />
                  <time />
                </div>
                <div>
                  <pi />
                  <lrf />
                </div>
              </mul>
            </cos>
          </mul>
        </add>
      </div>
    </div>
  </vertical>
</genome>
