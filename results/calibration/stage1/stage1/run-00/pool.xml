<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="26.984063612242707">
    <lrf orientation="216" range="30" threshold="196" />
    <horizontal>
      <sub>
        <mul>
          <sub>
            <sub>
              <sub>
                <time />
                <pi />
              </sub>
              <div>
                <add>
                  <sub>
                    <cos>
                      <sin>
                        <div>
                          <sin>
                            <sub>
                              <cos>
                                <sub>
                                  <time />
                                  <pi />
                                </sub>
                              </cos>
                              <sub>
                                <cos>
                                  <sub>
                                    <time />
                                    <pi />
                                  </sub>
                                </cos>
                                <sin>
                                  <time />
                                </sin>
                              </sub>
                            </sub>
                          </sin>
                          <sin>
                            <div>
                              <pi />
                              <const value="0.3767654177804076" />
                            </div>
                          </sin>
                        </div>
                      </sin>
                    </cos>
                    <segment_id />
                  </sub>
                  <sub>
                    <const value="1.6421767264871894" />
                    <pi />
                  </sub>
                </add>
                <time />
              </div>
            </sub>
            <add>
              <segment_id />
              <time />
            </add>
          </sub>
          <cos>
            <div>
              <sin>
                <add>
                  <cos>
                    <pi />
                  </cos>
                  <add>
                    <mul>
                      <segment_id />
                      <const value="1.7830065849355397" />
                    </mul>
                    <const value="1.0617270563257335" />
                  </add>
                </add>
              </sin>
              <cos>
                <cos>
                  <segment_id />
                </cos>
              </cos>
            </div>
          </cos>
        </mul>
        <segment_id />
      </sub>
    </horizontal>
    <vertical>
      <cos>
        <mul>
          <cos>
            <time />
          </cos>
          <const value="1.3600173107653069" />
        </mul>
      </cos>
    </vertical>
  </genome>
  <genome version="2" fitness="24.004240922690226">
    <lrf orientation="198" range="109" threshold="0" />
    <horizontal>
      <add>
        <div>
          <time />
          <cos>
            <sub>
              <sin>
                <div>
                  <sin>
                    <sub>
                      <cos>
                        <sub>
                          <time />
                          <cos>
                            <segment_id />
                          </cos>
                        </sub>
                      </cos>
                      <sub>
                        <cos>
                          <sub>
                            <time />
                            <pi />
                          </sub>
                        </cos>
                        <div>
                          <sin>
                            <sub>
                              <cos>
                                <add>
                                  <const value="1.4147198127897056" />
                                  <segment_id />
                                </add>
                              </cos>
                              <sin>
                                <add>
                                  <const value="1.4147198127897056" />
                                  <segment_id />
                                </add>
                              </sin>
                            </sub>
                          </sin>
                          <sin>
                            <div>
                              <pi />
                              <const value="0.3767654177804076" />
                            </div>
                          </sin>
                        </div>
                      </sub>
                    </sub>
                  </sin>
                  <sin>
                    <div>
                      <pi />
                      <const value="0.3767654177804076" />
                    </div>
                  </sin>
                </div>
              </sin>
              <time />
            </sub>
          </cos>
        </div>
        <add>
          <sub>
            <div>
              <sin>
                <add>
                  <cos>
                    <mul>
                      <div>
                        <cos>
                          <sub>
                            <add>
                              <segment_id />
                              <pi />
                            </add>
                            <div>
                              <segment_id />
                              <time />
                            </div>
                          </sub>
                        </cos>
                        <pi />
                      </div>
                      <sin>
                        <add>
                          <pi />
                          <const value="0.5248961281699602" />
                        </add>
                      </sin>
                    </mul>
                  </cos>
                  <const value="0.3767654177804076" />
                </add>
              </sin>
              <sin>
                <div>
                  <pi />
                  <const value="0.3767654177804076" />
                </div>
              </sin>
            </div>
            <segment_id />
          </sub>
          <sub>
            <const value="1.6421767264871894" />
            <pi />
          </sub>
        </add>
      </add>
    </horizontal>
    <vertical>
      <cos>
        <mul>
          <pi />
          <time />
        </mul>
      </cos>
    </vertical>
  </genome>
  <genome version="2" fitness="23.037105363765455">
    <lrf orientation="216" range="30" threshold="196" />
    <horizontal>
      <sub>
        <sub>
          <cos>
            <segment_id />
          </cos>
          <div>
            <segment_id />
            <time />
          </div>
        </sub>
        <add>
          <segment_id />
          <time />
        </add>
      </sub>
    </horizontal>
    <vertical>
      <cos>
        <mul>
          <sin>
            <sub>
              <sin>
                <cos>
                  <mul>
                    <sin>
                      <sub>
                        <sin>
                          <sin>
                            <cos>
                              <sin>
                                <sin>
                                  <time />
                                </sin>
                              </sin>
                            </cos>
                          </sin>
                        </sin>
                        <time />
                      </sub>
                    </sin>
                    <sub>
                      <pi />
                      <const value="1.57524260422538" />
                    </sub>
                  </mul>
                </cos>
              </sin>
              <time />
            </sub>
          </sin>
          <const value="1.3600173107653069" />
        </mul>
      </cos>
    </vertical>
  </genome>
  <genome version="2" fitness="22.69561213675897">
    <lrf orientation="216" range="30" threshold="196" />
    <horizontal>
      <sub>
        <mul>
          <sub>
            <add>
              <segment_id />
              <const value="0.3767654177804076" />
            </add>
            <add>
              <sub>
                <const value="1.6421767264871894" />
                <pi />
              </sub>
              <time />
            </add>
          </sub>
          <cos>
            <div>
              <mul>
                <sub>
                  <add>
                    <cos>
                      <add>
                        <add>
                          <time />
                          <const value="1.7127061437411215" />
                        </add>
                        <const value="0.46729554473587886" />
                      </add>
                    </cos>
                    <const value="0.3767654177804076" />
                  </add>
                  <const value="1.4147198127897056" />
                </sub>
                <cos>
                  <cos>
                    <segment_id />
                  </cos>
                </cos>
              </mul>
              <cos>
                <cos>
                  <sub>
                    <time />
                    <pi />
                  </sub>
                </cos>
              </cos>
            </div>
          </cos>
        </mul>
        <segment_id />
      </sub>
    </horizontal>
    <vertical>
      <sin>
        <mul>
          <sin>
            <sub>
              <sin>
                <cos>
                  <cos>
                    <mul>
                      <sin>
                        <time />
                      </sin>
                      <const value="1.3600173107653069" />
                    </mul>
                  </cos>
                </cos>
              </sin>
              <time />
            </sub>
          </sin>
          <sub>
            <pi />
            <const value="1.57524260422538" />
          </sub>
        </mul>
      </sin>
    </vertical>
  </genome>
  <genome version="2" fitness="20.19710106089473">
    <lrf orientation="198" range="109" threshold="0" />
    <horizontal>
      <add>
        <div>
          <time />
          <cos>
            <sub>
              <sin>
                <div>
                  <sin>
                    <sub>
                      <cos>
                        <sub>
                          <time />
                          <cos>
                            <segment_id />
                          </cos>
                        </sub>
                      </cos>
                      <sub>
                        <cos>
                          <sub>
                            <time />
                            <pi />
                          </sub>
                        </cos>
                        <div>
                          <sin>
                            <sub>
                              <cos>
                                <add>
                                  <const value="1.4147198127897056" />
                                  <segment_id />
                                </add>
                              </cos>
                              <sin>
                                <add>
                                  <const value="1.4147198127897056" />
                                  <segment_id />
                                </add>
                              </sin>
                            </sub>
                          </sin>
                          <sin>
                            <div>
                              <pi />
                              <const value="0.3767654177804076" />
                            </div>
                          </sin>
                        </div>
                      </sub>
                    </sub>
                  </sin>
                  <sin>
                    <div>
                      <pi />
                      <const value="0.3767654177804076" />
                    </div>
                  </sin>
                </div>
              </sin>
              <time />
            </sub>
          </cos>
        </div>
        <add>
          <sub>
            <div>
              <sin>
                <sub>
                  <cos>
                    <sub>
                      <time />
                      <pi />
                    </sub>
                  </cos>
                  <sub>
                    <cos>
                      <sub>
                        <time />
                        <pi />
                      </sub>
                    </cos>
                    <sin>
                      <time />
                    </sin>
                  </sub>
                </sub>
              </sin>
              <sin>
                <div>
                  <pi />
                  <const value="0.3767654177804076" />
                </div>
              </sin>
            </div>
            <segment_id />
          </sub>
          <sub>
            <const value="1.6421767264871894" />
            <pi />
          </sub>
        </add>
      </add>
    </horizontal>
    <vertical>
      <mul>
        <sin>
          <sin>
            <cos>
              <sin>
                <sin>
                  <time />
                </sin>
              </sin>
            </cos>
          </sin>
        </sin>
        <const value="1.3600173107653069" />
      </mul>
    </vertical>
  </genome>
  <genome version="2" fitness="19.91582129497272">
    <lrf orientation="216" range="30" threshold="196" />
    <horizontal>
      <sub>
        <mul>
          <sin>
            <sub>
              <mul>
                <const value="1.302429825061492" />
                <pi />
              </mul>
              <const value="1.5996931527491214" />
            </sub>
          </sin>
          <sin>
            <add>
              <pi />
              <const value="0.5248961281699602" />
            </add>
          </sin>
        </mul>
        <segment_id />
      </sub>
    </horizontal>
    <vertical>
      <cos>
        <mul>
          <sin>
            <sub>
              <sin>
                <cos>
                  <mul>
                    <sin>
                      <sub>
                        <sin>
                          <sin>
                            <cos>
                              <sin>
                                <sin>
                                  <time />
                                </sin>
                              </sin>
                            </cos>
                          </sin>
                        </sin>
                        <time />
                      </sub>
                    </sin>
                    <sub>
                      <pi />
                      <const value="1.57524260422538" />
                    </sub>
                  </mul>
                </cos>
              </sin>
              <time />
            </sub>
          </sin>
          <const value="1.3600173107653069" />
        </mul>
      </cos>
    </vertical>
  </genome>
</genomes>
